#include "history.hpp"

#include <utility>

namespace mote::editor {

History::History(Document initial, std::size_t capacity) : capacity_(capacity < 2 ? 2 : capacity) {
    reset(std::move(initial));
}

void History::reset(Document document) {
    entries_.clear();
    entries_.push_back({"", "", std::move(document), next_id_++});
    position_ = 0;
    saved_id_ = entries_.front().id;
    open_ = false;
}

void History::record(std::string label, Document next, const std::string& merge_key) {
    entries_.resize(position_ + 1);  // what could have been redone is gone
    Entry& last = entries_.back();
    if (open_ && !merge_key.empty() && merge_key == last.merge_key && position_ > 0) {
        // Same gesture: the step keeps its label and the state before it,
        // and takes the newest state (a new id: it differs from the saved one).
        last.document = std::move(next);
        last.id = next_id_++;
        return;
    }
    entries_.push_back({std::move(label), merge_key, std::move(next), next_id_++});
    if (entries_.size() > capacity_) entries_.erase(entries_.begin());
    position_ = entries_.size() - 1;
    open_ = !merge_key.empty();
}

const std::string& History::undo_label() const {
    static const std::string none;
    return can_undo() ? entries_[position_].label : none;
}

const std::string& History::redo_label() const {
    static const std::string none;
    return can_redo() ? entries_[position_ + 1].label : none;
}

bool History::undo() {
    open_ = false;
    if (!can_undo()) return false;
    --position_;
    return true;
}

bool History::redo() {
    open_ = false;
    if (!can_redo()) return false;
    ++position_;
    return true;
}

bool History::rewind_to(Mark mark) {
    for (std::size_t k = 0; k < entries_.size(); ++k) {
        if (entries_[k].id != mark.id) continue;
        entries_.resize(k + 1);
        position_ = k;
        open_ = false;
        return true;
    }
    return false;
}

}  // namespace mote::editor
