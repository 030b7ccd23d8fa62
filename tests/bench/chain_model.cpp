#include "chain_model.h"

namespace ergon::bench {

model::Component makeChainModel(int cells) {
  using model::ElementKind;
  model::Component c;
  c.name = "chain-" + std::to_string(cells);
  c.description = "Chain of mass-spring-damper cells driven by a force step.";
  c.parameters = {{"m", 1.0, "kg", "mass of each cell"},
                  {"k", 100.0, "N/m", "spring stiffness"},
                  {"b", 0.5, "N*s/m", "damping"},
                  {"F0", 1.0, "N", "force on the first mass"}};
  c.run.present = true;
  c.run.tEnd = 10.0;
  c.run.step = 0.01;
  c.run.rtol = 1e-6;
  c.run.atol = 1e-8;

  // Elements and bonds, cell by cell.
  auto element = [&](const std::string& id, ElementKind kind, const char* key, const char* value,
                     double x, double y) {
    model::Element e;
    e.id = id;
    e.kind = kind;
    if (key) e.properties[key] = value;
    e.position = {x, y};
    c.elements.push_back(e);
  };
  auto bond = [&](const std::string& from, const std::string& to) {
    model::Bond b;
    b.from.element = from;
    b.to.element = to;
    c.bonds.push_back(b);
  };
  element("force", ElementKind::Se, "e", "F0", -100.0, 0.0);
  for (int i = 1; i <= cells; ++i) {
    std::string n = std::to_string(i);
    double x = 200.0 * i;
    element("v" + n, ElementKind::OneJunction, nullptr, nullptr, x, 0.0);
    element("mass" + n, ElementKind::I, "I", "m", x, -80.0);
    element("z" + n, ElementKind::ZeroJunction, nullptr, nullptr, x + 100.0, 0.0);
    element("s" + n, ElementKind::OneJunction, nullptr, nullptr, x + 100.0, 80.0);
    element("spring" + n, ElementKind::C, "C", "1/k", x + 60.0, 160.0);
    element("damper" + n, ElementKind::R, "R", "b", x + 140.0, 160.0);
  }
  bond("force", "v1");
  for (int i = 1; i <= cells; ++i) {
    std::string n = std::to_string(i);
    bond("v" + n, "mass" + n);
    bond("v" + n, "z" + n);
    if (i < cells) bond("z" + n, "v" + std::to_string(i + 1));
    bond("z" + n, "s" + n);
    bond("s" + n, "spring" + n);
    bond("s" + n, "damper" + n);
  }
  c.outputs.push_back({"x1", "spring1.q", "m"});
  c.outputs.push_back({"v_last", "mass" + std::to_string(cells) + ".f", "m/s"});
  return c;
}

}  // namespace ergon::bench
