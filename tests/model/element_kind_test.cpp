// Tests of libs/model/src/element_kind.cpp: kind names, classification, ports and the
// property keys each kind accepts.

#include "ergon/model/element_kind.h"

#include <gtest/gtest.h>

#include <set>

#include "ergon/model/bgm_file.h"

namespace ergon::model {
namespace {

// Every kind, in declaration order.
const std::vector<ElementKind> kAllKinds = {ElementKind::Se,          ElementKind::Sf,
                                            ElementKind::C,           ElementKind::I,
                                            ElementKind::R,           ElementKind::TF,
                                            ElementKind::GY,          ElementKind::MTF,
                                            ElementKind::MGY,         ElementKind::ZeroJunction,
                                            ElementKind::OneJunction, ElementKind::PowerPort,
                                            ElementKind::SignalInput, ElementKind::SignalOutput,
                                            ElementKind::Bundle,      ElementKind::Expression,
                                            ElementKind::Gain,        ElementKind::Sum,
                                            ElementKind::Integrator,  ElementKind::Table,
                                            ElementKind::Ipc,         ElementKind::Component};

// The file names of the kinds are the documented ones.
TEST(ElementKind, NamesAreTheFileFormatNames) {
  EXPECT_EQ(kindName(ElementKind::Se), "Se");
  EXPECT_EQ(kindName(ElementKind::Sf), "Sf");
  EXPECT_EQ(kindName(ElementKind::ZeroJunction), "0");
  EXPECT_EQ(kindName(ElementKind::OneJunction), "1");
  EXPECT_EQ(kindName(ElementKind::PowerPort), "port");
  EXPECT_EQ(kindName(ElementKind::SignalInput), "input");
  EXPECT_EQ(kindName(ElementKind::SignalOutput), "output");
  EXPECT_EQ(kindName(ElementKind::Expression), "expr");
  EXPECT_EQ(kindName(ElementKind::Integrator), "integrator");
  EXPECT_EQ(kindName(ElementKind::Component), "component");
}

// kindFromName inverts kindName for every kind, and allKindNames lists each once.
TEST(ElementKind, NameRoundTripForEveryKind) {
  std::set<std::string> names;
  for (ElementKind k : kAllKinds) {
    std::string name = kindName(k);
    ASSERT_TRUE(kindFromName(name).has_value()) << name;
    EXPECT_EQ(*kindFromName(name), k) << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), kAllKinds.size());
  std::vector<std::string> listed = allKindNames();
  EXPECT_EQ(listed.size(), kAllKinds.size());
  EXPECT_EQ(std::set<std::string>(listed.begin(), listed.end()), names);
}

// Unknown, differently cased and empty names are not kinds.
TEST(ElementKind, UnknownNamesGiveNothing) {
  for (const char* name : {"", "se", "SE", "zero", "Component", "TF ", "2", "?"})
    EXPECT_FALSE(kindFromName(name).has_value()) << "'" << name << "'";
}

// Each kind is exactly one of: power element, signal block, component instance.
TEST(ElementKind, ClassificationIsAPartition) {
  for (ElementKind k : kAllKinds) {
    // Hierarchy: instances, and bundles (ports of both kinds, lowered before flattening).
    int classes = int(isPowerElement(k)) + int(isSignalBlock(k)) +
                  int(k == ElementKind::Component || k == ElementKind::Bundle);
    EXPECT_EQ(classes, 1) << kindName(k);
  }
  EXPECT_TRUE(isJunction(ElementKind::ZeroJunction));
  EXPECT_TRUE(isJunction(ElementKind::OneJunction));
  for (ElementKind k : kAllKinds) {
    if (isJunction(k)) {
      EXPECT_TRUE(isPowerElement(k)) << kindName(k);
    }
  }
  EXPECT_TRUE(isPowerElement(ElementKind::PowerPort));
  EXPECT_FALSE(isPowerElement(ElementKind::SignalInput));
  EXPECT_TRUE(isSignalBlock(ElementKind::SignalOutput));
  EXPECT_FALSE(isSignalBlock(ElementKind::Component));
}

// One-ports have "p", two-ports "p1" and "p2", junctions, ports and blocks none.
TEST(ElementKind, PowerPortNames) {
  for (ElementKind k :
       {ElementKind::Se, ElementKind::Sf, ElementKind::C, ElementKind::I, ElementKind::R})
    EXPECT_EQ(powerPortNames(k), std::vector<std::string>{"p"}) << kindName(k);
  for (ElementKind k : {ElementKind::TF, ElementKind::GY, ElementKind::MTF, ElementKind::MGY})
    EXPECT_EQ(powerPortNames(k), (std::vector<std::string>{"p1", "p2"})) << kindName(k);
  for (ElementKind k : kAllKinds) {
    if (isJunction(k) || !isPowerElement(k) || k == ElementKind::PowerPort) {
      EXPECT_TRUE(powerPortNames(k).empty()) << kindName(k);
    }
  }
}

// The property keys of each kind, in the canonical order.
TEST(ElementKind, PropertyKeysPerKind) {
  using V = std::vector<std::string>;
  EXPECT_EQ(propertyKeys(ElementKind::Se), V{"e"});
  EXPECT_EQ(propertyKeys(ElementKind::Sf), V{"f"});
  EXPECT_EQ(propertyKeys(ElementKind::C), (V{"C", "e", "q0", "q"}));
  EXPECT_EQ(propertyKeys(ElementKind::I), (V{"I", "f", "p0"}));
  EXPECT_EQ(propertyKeys(ElementKind::R), (V{"R", "e", "f"}));
  EXPECT_EQ(propertyKeys(ElementKind::TF), V{"m"});
  EXPECT_EQ(propertyKeys(ElementKind::MTF), V{"m"});
  EXPECT_EQ(propertyKeys(ElementKind::GY), V{"r"});
  EXPECT_EQ(propertyKeys(ElementKind::MGY), V{"r"});
  EXPECT_EQ(propertyKeys(ElementKind::Expression), (V{"expr", "shape"}));
  EXPECT_EQ(propertyKeys(ElementKind::Gain), (V{"k", "shape"}));
  EXPECT_EQ(propertyKeys(ElementKind::Sum), (V{"signs", "shape"}));
  EXPECT_EQ(propertyKeys(ElementKind::Integrator), (V{"x0", "shape"}));
  EXPECT_EQ(propertyKeys(ElementKind::SignalInput), V{"shape"});
  EXPECT_EQ(propertyKeys(ElementKind::SignalOutput), V{"shape"});
  EXPECT_EQ(propertyKeys(ElementKind::Bundle), (V{"type", "members"}));
  EXPECT_EQ(propertyKeys(ElementKind::Table), (V{"data", "file", "interpolation"}));
  EXPECT_EQ(propertyKeys(ElementKind::Component), V{"ref"});
  for (ElementKind k :
       {ElementKind::ZeroJunction, ElementKind::OneJunction, ElementKind::PowerPort})
    EXPECT_TRUE(propertyKeys(k).empty()) << kindName(k);
}

// The loader accepts every property key of every kind (and writes them back in key order).
TEST(ElementKind, LoaderAcceptsEveryPropertyKeyOfEveryKind) {
  for (ElementKind k : kAllKinds) {
    std::string props;
    for (const auto& key : propertyKeys(k))
      props += ", \"" + key + "\": \"1\"";
    // A bundle's members are checked when read (bundle.h): a real one.
    if (k == ElementKind::Bundle)
      props = R"(, "type": "frame", "members": [{"name": "t", "bond": 1, "direction": "in"}])";
    const std::string text =
        R"({"format": "ergon-bgm", "version": 1, "elements": [{"id": "x", "kind": ")" +
        kindName(k) + "\"" + props + "}]}";
    Component c = parseComponent(text, "kinds.bgm");
    ASSERT_EQ(c.elements.size(), 1u) << kindName(k);
    EXPECT_EQ(c.elements[0].kind, k);
    EXPECT_EQ(c.elements[0].properties.size(), propertyKeys(k).size()) << kindName(k);
    std::string out = serializeComponent(c);
    size_t last = 0;
    for (const auto& key : propertyKeys(k)) {
      size_t at = out.find("\"" + key + "\": ");
      ASSERT_NE(at, std::string::npos) << kindName(k) << " " << key << "\n" << out;
      EXPECT_GT(at, last) << kindName(k) << " key order";
      last = at;
    }
  }
}

}  // namespace
}  // namespace ergon::model
