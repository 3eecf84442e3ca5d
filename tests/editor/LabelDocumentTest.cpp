// The label document: single edits, brush strokes as one undo step, undo/redo order, the
// dirty state and bad input.
#include <gtest/gtest.h>

#include "tessera/editor/LabelDocument.h"

namespace tessera::editor {
namespace {

using format::RenderLabel;

LabelDocument makeDoc() {
    auto doc = LabelDocument::fromLabels({{0, 1, 2, 0}, {2, 2}});
    EXPECT_TRUE(doc.ok());
    return std::move(doc).value();
}

TEST(LabelDocument, EditUndoRedo) {
    LabelDocument doc = makeDoc();
    EXPECT_FALSE(doc.dirty());
    EXPECT_FALSE(doc.canUndo());
    ASSERT_TRUE(doc.setLabel(0, 1, RenderLabel::Swarp).ok());
    EXPECT_EQ(doc.label(0, 1), RenderLabel::Swarp);
    EXPECT_TRUE(doc.dirty());
    EXPECT_EQ(doc.changedCount(), 1u);
    ASSERT_TRUE(doc.setLabel(1, 0, RenderLabel::Fplan).ok());
    EXPECT_EQ(doc.changedCount(), 2u);

    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.label(1, 0), RenderLabel::Swarp);
    EXPECT_EQ(doc.label(0, 1), RenderLabel::Swarp);
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.label(0, 1), RenderLabel::Plan);
    EXPECT_FALSE(doc.dirty());
    EXPECT_FALSE(doc.undo());
    ASSERT_TRUE(doc.redo());
    EXPECT_EQ(doc.label(0, 1), RenderLabel::Swarp);
    ASSERT_TRUE(doc.redo());
    EXPECT_EQ(doc.label(1, 0), RenderLabel::Fplan);
    EXPECT_FALSE(doc.redo());

    // A new edit clears the redo stack.
    ASSERT_TRUE(doc.undo());
    ASSERT_TRUE(doc.setLabel(0, 3, RenderLabel::Plan).ok());
    EXPECT_FALSE(doc.canRedo());
    EXPECT_EQ(doc.label(1, 0), RenderLabel::Swarp);
}

TEST(LabelDocument, NoOpEditRecordsNothing) {
    LabelDocument doc = makeDoc();
    const uint64_t revision = doc.revision();
    ASSERT_TRUE(doc.setLabel(0, 0, RenderLabel::Fplan).ok());
    EXPECT_FALSE(doc.canUndo());
    EXPECT_EQ(doc.revision(), revision);
}

TEST(LabelDocument, BrushStrokeIsOneUndoStep) {
    LabelDocument doc = makeDoc();
    doc.beginStroke();
    ASSERT_TRUE(doc.paint(0, 0, RenderLabel::Swarp).ok());
    ASSERT_TRUE(doc.paint(0, 1, RenderLabel::Swarp).ok());
    ASSERT_TRUE(doc.paint(0, 0, RenderLabel::Plan).ok());  // painted twice in one stroke
    ASSERT_TRUE(doc.paint(0, 2, RenderLabel::Swarp).ok());  // already SWARP: no change
    doc.endStroke();
    EXPECT_EQ(doc.label(0, 0), RenderLabel::Plan);
    EXPECT_EQ(doc.label(0, 1), RenderLabel::Swarp);
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.label(0, 0), RenderLabel::Fplan);  // the value before the stroke
    EXPECT_EQ(doc.label(0, 1), RenderLabel::Plan);
    EXPECT_FALSE(doc.canUndo());
    ASSERT_TRUE(doc.redo());
    EXPECT_EQ(doc.label(0, 0), RenderLabel::Plan);
    EXPECT_EQ(doc.label(0, 1), RenderLabel::Swarp);
}

TEST(LabelDocument, SavedStateAndBadInput) {
    LabelDocument doc = makeDoc();
    ASSERT_TRUE(doc.setLabel(0, 1, RenderLabel::Fplan).ok());
    doc.markSaved();
    EXPECT_FALSE(doc.dirty());
    ASSERT_TRUE(doc.undo());
    EXPECT_TRUE(doc.dirty());  // undo past a save makes it dirty again

    EXPECT_FALSE(doc.setLabel(2, 0, RenderLabel::Plan).ok());
    EXPECT_FALSE(doc.setLabel(0, 4, RenderLabel::Plan).ok());
    EXPECT_TRUE(doc.setLabel(0, 0, RenderLabel::Mesh).ok());
    EXPECT_FALSE(doc.setLabel(0, 0, static_cast<RenderLabel>(4)).ok());
    EXPECT_FALSE(LabelDocument::fromLabels({{0, 4}}).ok());
}

}  // namespace
}  // namespace tessera::editor
