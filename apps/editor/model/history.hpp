#pragma once
/// Undo and redo as a list of whole documents. A scene holds a handful of
/// emitters, a few kilobytes each, so keeping every state is simpler and
/// safer than inverting each kind of edit: undo can never drift from what
/// the edit did, and every command gets undo for free.
///
/// A drag of a slider makes hundreds of edits; edits that carry the same
/// merge key one after another, with no seal() between them, become one
/// step (the UI seals when the widget is released).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "document.hpp"

namespace mote::editor {

class History {
public:
    /// At most `capacity` steps are kept; the oldest are dropped.
    explicit History(Document initial, std::size_t capacity = 256);

    const Document& current() const { return entries_[position_].document; }

    /// Records `next` as the state after an edit named `label` (for the
    /// menu: "Undo Edit rate"). Drops what could have been redone.
    void record(std::string label, Document next, const std::string& merge_key = {});
    /// Ends a gesture: the next edit starts a new step whatever its key.
    void seal() { open_ = false; }

    bool can_undo() const { return position_ > 0; }
    bool can_redo() const { return position_ + 1 < entries_.size(); }
    /// Labels of the step undo would revert and redo would apply ("" when none).
    const std::string& undo_label() const;
    const std::string& redo_label() const;
    bool undo();
    bool redo();

    /// A number naming the current state; equal numbers, equal documents.
    std::uint64_t state_id() const { return entries_[position_].id; }
    /// Where the document is on disk: dirty() compares with it.
    void mark_saved() { saved_id_ = state_id(); }
    /// The saved state is not known to be any entry (a file that changed on disk).
    void mark_unsaved() { saved_id_ = 0; }
    bool dirty() const { return saved_id_ != state_id(); }

    /// Replaces everything with one state (a file opened, or a scene
    /// restored when play stops).
    void reset(Document document);

    /// Position marker for rewind_to(): the editor takes one when the
    /// scene's play starts.
    struct Mark {
        std::uint64_t id = 0;
    };
    Mark mark() const { return {state_id()}; }
    /// Goes back to the marked state and forgets the steps after it, as if
    /// they were never made (edits while playing are not kept). False, and
    /// nothing changes, when the mark is no longer in the list.
    bool rewind_to(Mark mark);

    std::size_t steps() const { return entries_.size(); }

private:
    struct Entry {
        std::string label;
        std::string merge_key;
        Document document;
        std::uint64_t id = 0;
    };
    std::vector<Entry> entries_;
    std::size_t position_ = 0;
    std::size_t capacity_;
    std::uint64_t next_id_ = 1;
    std::uint64_t saved_id_ = 0;
    bool open_ = false;
};

}  // namespace mote::editor
