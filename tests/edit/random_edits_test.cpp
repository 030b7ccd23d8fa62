// Long seeded sequences of random commands: every refused command leaves the document as it
// was, and undoing everything then redoing everything passes through the same texts.

#include <gtest/gtest.h>

#include <random>

#include "edit_test_util.h"
#include "ergon/base/error.h"

namespace ergon::edit_test {
namespace {

using edit::Session;
using model::ElementKind;

// Picks random commands against the current document.
class RandomEdits {
 public:
  explicit RandomEdits(unsigned seed) : random_(seed) {}

  std::unique_ptr<edit::Command> next(const model::Component& c) {
    switch (pick(12)) {
      case 0:
        return edit::moveElements({}, someIds(c), {real(), real()}, pick(3));
      case 1:
        return edit::rotateElements({}, someIds(c), 90.0 * pick(4));
      case 2:
        return edit::setElementProperty({}, anyId(c), "k",
                                        pick(2) ? model::Value(real()) : model::Value());
      case 3:
        return edit::renameElement({}, anyId(c), "n" + std::to_string(pick(40)));
      case 4: {
        edit::Selection s;
        s.elements = someIds(c);
        if (!c.bonds.empty() && pick(2)) s.bonds.push_back(pick(static_cast<int>(c.bonds.size())));
        return edit::removeItems({}, s);
      }
      case 5: {
        const ElementKind kinds[] = {ElementKind::C, ElementKind::ZeroJunction, ElementKind::Gain,
                                     ElementKind::TF};
        return edit::addElement({}, element("", kinds[pick(4)], {real(), real()}));
      }
      case 6:
        return edit::addBond({}, bond(anyId(c), anyId(c) + (pick(2) ? ".p1" : "")));
      case 7:
        return edit::addSignal({}, signal(anyId(c), anyId(c)));
      case 8: {
        if (c.bonds.empty() || pick(2)) return edit::reverseBond({}, pick(3));
        return edit::setBondPoints({}, pick(static_cast<int>(c.bonds.size())), {{real(), real()}});
      }
      case 9:
        return edit::paste({}, edit::copyToText(c, elements(someIds(c))), {real(), real()});
      case 10:
        return edit::makeComponent({}, elements(someIds(c)), "D" + std::to_string(pick(5)),
                                   "cell" + std::to_string(pick(5)));
      default:
        return edit::setRunSettings({}, model::RunSettings{real(), 0.1, 1e-6, 1e-8, {}, true});
    }
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }
  double real() { return std::uniform_real_distribution<double>(-50.0, 50.0)(random_); }
  std::string anyId(const model::Component& c) {
    if (c.elements.empty() || pick(10) == 0) return "ghost";
    return c.elements[static_cast<size_t>(pick(static_cast<int>(c.elements.size())))].id;
  }
  std::vector<std::string> someIds(const model::Component& c) {
    std::vector<std::string> ids;
    for (int i = 0, n = 1 + pick(3); i < n; ++i)
      ids.push_back(anyId(c));
    return ids;
  }
  std::mt19937 random_;
};

TEST(RandomEdits, RefusedCommandsChangeNothingAndHistoryReplaysExactly) {
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    Session session(model::loadComponentFile(modelPath("examples/signal-blocks.bgm")));
    RandomEdits edits(seed);
    std::vector<std::string> texts{textOf(session)};
    int refused = 0;
    for (int step = 0; step < 300; ++step) {
      const std::string before = textOf(session);
      const size_t size = session.historySize();
      try {
        session.execute(edits.next(session.document()));
      } catch (const ergon::InputError&) {
        ++refused;
        ASSERT_EQ(textOf(session), before) << "a refused command changed the document";
        ASSERT_EQ(session.historySize(), size);
        continue;
      }
      // A merged drag step replaces the last text.
      if (session.historySize() == size)
        texts.back() = textOf(session);
      else
        texts.push_back(textOf(session));
      // Now and then a reload of the text gives the same document.
      if (step % 25 == 0) {
        ASSERT_EQ(model::serializeComponent(model::parseComponent(texts.back(), "edited")),
                  texts.back());
      }
    }
    EXPECT_GT(refused, 10);
    ASSERT_EQ(texts.size(), session.historySize() + 1);
    EXPECT_GT(session.historySize(), 50u);

    // Back to the start, then forward to the end, through the same texts.
    for (size_t i = texts.size() - 1; i > 0; --i) {
      ASSERT_EQ(textOf(session), texts[i]);
      session.undo();
    }
    ASSERT_EQ(textOf(session), texts[0]);
    for (size_t i = 1; i < texts.size(); ++i) {
      session.redo();
      ASSERT_EQ(textOf(session), texts[i]);
    }
  }
}

}  // namespace
}  // namespace ergon::edit_test
