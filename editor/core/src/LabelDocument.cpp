#include "tessera/editor/LabelDocument.h"

#include <algorithm>

namespace tessera::editor {

Result<LabelDocument> LabelDocument::fromLabels(std::vector<std::vector<uint8_t>> labels) {
    for (size_t v = 0; v < labels.size(); ++v)
        for (size_t s = 0; s < labels[v].size(); ++s)
            if (labels[v][s] >= format::kLabelCount)
                return makeError("view {}: superpixel {} has label {} (not 0..2)", v, s, labels[v][s]);
    LabelDocument doc;
    doc.m_labels = std::move(labels);
    doc.m_saved = doc.m_labels;
    return doc;
}

Status LabelDocument::check(uint32_t view, uint32_t superpixel, format::RenderLabel label) const {
    if (view >= m_labels.size()) return makeError("no view {} (the package has {})", view, m_labels.size());
    if (superpixel >= m_labels[view].size())
        return makeError("view {}: no superpixel {} (it has {})", view, superpixel, m_labels[view].size());
    if (static_cast<uint32_t>(label) >= format::kLabelCount)
        return makeError("label {} is not FPLAN, PLAN or SWARP", static_cast<int>(label));
    return {};
}

Status LabelDocument::setLabel(uint32_t view, uint32_t superpixel, format::RenderLabel label) {
    TESSERA_CHECK(check(view, superpixel, label));
    const uint8_t before = m_labels[view][superpixel];
    const auto after = static_cast<uint8_t>(label);
    if (before == after) return {};
    const std::vector<LabelChange> edit{{view, superpixel, before, after}};
    apply(edit, true);
    m_undo.push_back(edit);
    m_redo.clear();
    return {};
}

void LabelDocument::beginStroke() {
    if (m_inStroke) endStroke();
    m_inStroke = true;
    m_stroke.clear();
}

Status LabelDocument::paint(uint32_t view, uint32_t superpixel, format::RenderLabel label) {
    if (!m_inStroke) return setLabel(view, superpixel, label);
    TESSERA_CHECK(check(view, superpixel, label));
    const uint8_t before = m_labels[view][superpixel];
    const auto after = static_cast<uint8_t>(label);
    if (before == after) return {};
    const std::vector<LabelChange> one{{view, superpixel, before, after}};
    apply(one, true);
    m_stroke.push_back(one.front());
    return {};
}

void LabelDocument::endStroke() {
    if (!m_inStroke) return;
    m_inStroke = false;
    if (m_stroke.empty()) return;
    m_undo.push_back(std::move(m_stroke));
    m_stroke.clear();
    m_redo.clear();
}

void LabelDocument::apply(const std::vector<LabelChange>& edit, bool forward) {
    if (forward) {
        for (const LabelChange& c : edit) m_labels[c.view][c.superpixel] = c.after;
    } else {
        // Backwards, so that a stroke passing a superpixel twice restores the first value.
        for (auto it = edit.rbegin(); it != edit.rend(); ++it) m_labels[it->view][it->superpixel] = it->before;
    }
    ++m_revision;
}

bool LabelDocument::undo() {
    endStroke();
    if (m_undo.empty()) return false;
    apply(m_undo.back(), false);
    m_redo.push_back(std::move(m_undo.back()));
    m_undo.pop_back();
    return true;
}

bool LabelDocument::redo() {
    endStroke();
    if (m_redo.empty()) return false;
    apply(m_redo.back(), true);
    m_undo.push_back(std::move(m_redo.back()));
    m_redo.pop_back();
    return true;
}

bool LabelDocument::dirty() const { return m_labels != m_saved; }

size_t LabelDocument::changedCount() const {
    size_t n = 0;
    for (size_t v = 0; v < m_labels.size(); ++v)
        for (size_t s = 0; s < m_labels[v].size(); ++s) n += m_labels[v][s] != m_saved[v][s] ? 1 : 0;
    return n;
}

}  // namespace tessera::editor
