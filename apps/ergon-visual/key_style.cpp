#include "key_style.h"

#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>

namespace ergon::visual {

vtkStandardNewMacro(KeyStyle);

void KeyStyle::OnChar() {
  // A printable character: the viewer's, or VTK's when the viewer does not own it.
  const char code = GetInteractor()->GetKeyCode();
  const bool printable = code >= ' ' && code <= '~';
  if (printable) {
    const std::string key = code == ' ' ? std::string("space") : std::string(1, code);
    const bool handled = onKey && onKey(key);
    if (handled || (ownsCharacter && ownsCharacter(code))) return;
  }
  vtkInteractorStyleTrackballCamera::OnChar();
}

void KeyStyle::OnKeyPress() {
  // Only named keys (a symbol of more than one character, not "space"): the characters come
  // again as Char events and are handled there, once.
  const char* sym = GetInteractor()->GetKeySym();
  const std::string key = sym != nullptr ? sym : "";
  if (key.size() > 1 && key != "space" && onKey && onKey(key)) return;
  vtkInteractorStyleTrackballCamera::OnKeyPress();
}

}  // namespace ergon::visual
