#pragma once
// The labels being edited: one RenderLabel byte per superpixel per view, with undo/redo.
// An edit is a set of (view, superpixel, before, after) changes; a brush stroke is one edit
// however many superpixels it paints over (beginStroke .. endStroke). Pure logic.

#include <cstdint>
#include <span>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/format/ChunkLayouts.h"

namespace tessera::editor {

struct LabelChange {
    uint32_t view = 0;
    uint32_t superpixel = 0;
    uint8_t before = 0, after = 0;
};

class LabelDocument {
public:
    LabelDocument() = default;
    // The labels as the package stores them (each in 0..2), one vector per view.
    static Result<LabelDocument> fromLabels(std::vector<std::vector<uint8_t>> labels);

    uint32_t viewCount() const { return static_cast<uint32_t>(m_labels.size()); }
    std::span<const uint8_t> labels(uint32_t view) const { return m_labels.at(view); }
    const std::vector<std::vector<uint8_t>>& allLabels() const { return m_labels; }
    format::RenderLabel label(uint32_t view, uint32_t superpixel) const {
        return static_cast<format::RenderLabel>(m_labels.at(view).at(superpixel));
    }

    // One undoable edit. Out-of-range views or superpixels are errors; setting a label to
    // what it already is records nothing.
    Status setLabel(uint32_t view, uint32_t superpixel, format::RenderLabel label);

    // A brush stroke: every paint() between begin and end is one undoable edit.
    void beginStroke();
    Status paint(uint32_t view, uint32_t superpixel, format::RenderLabel label);
    void endStroke();
    bool inStroke() const { return m_inStroke; }

    bool canUndo() const { return !m_undo.empty(); }
    bool canRedo() const { return !m_redo.empty(); }
    bool undo();
    bool redo();
    size_t undoDepth() const { return m_undo.size(); }
    size_t redoDepth() const { return m_redo.size(); }

    // Whether the labels differ from the last saved (or loaded) state.
    bool dirty() const;
    void markSaved() { m_saved = m_labels; }
    // Superpixels whose label differs from the saved state.
    size_t changedCount() const;
    // Bumped by every change (the GUI redraws overlays when it moves).
    uint64_t revision() const { return m_revision; }

private:
    Status check(uint32_t view, uint32_t superpixel, format::RenderLabel label) const;
    void apply(const std::vector<LabelChange>& edit, bool forward);

    std::vector<std::vector<uint8_t>> m_labels, m_saved;
    std::vector<std::vector<LabelChange>> m_undo, m_redo;
    std::vector<LabelChange> m_stroke;
    bool m_inStroke = false;
    uint64_t m_revision = 0;
};

}  // namespace tessera::editor
