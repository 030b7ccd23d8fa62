#pragma once
// KeyStyle: VTK's trackball camera with the viewer's keys in front of VTK's own. X delivers
// one key press as two VTK events, KeyPress (the key symbol) and then Char (the character);
// each key is handed to the viewer once: printable characters from Char, named keys (arrows)
// from KeyPress.

#include <vtkInteractorStyleTrackballCamera.h>

#include <functional>
#include <string>

namespace ergon::visual {

class KeyStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static KeyStyle* New();
  vtkTypeMacro(KeyStyle, vtkInteractorStyleTrackballCamera)

      /// The viewer's keys: called with a character ("t", "1", "space" for ' ') or a named key
      /// ("Up", "Left", ...); true when it was handled. A printable character for which it
      /// returns false goes on to VTK unless `ownsCharacter` says it is the viewer's.
      std::function<bool(const std::string&)> onKey;
  /// True for the characters VTK must never see (its 't' and 'c' switch interaction modes,
  /// its 'r' frames the bounds, '3' toggles stereo, 'p' picks).
  std::function<bool(char)> ownsCharacter;

  void OnChar() override;
  void OnKeyPress() override;
};

}  // namespace ergon::visual
