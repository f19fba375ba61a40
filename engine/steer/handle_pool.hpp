#pragma once
// Slots addressed by generation-checked handles (AgentId, ObstacleId): an id is {slot + 1,
// generation}, so the zero id is null, and removing an item bumps its slot's generation so that
// every outstanding id of it becomes stale.
//
// Slot reuse is part of the results: agents are processed in slot order, so the slot an add
// lands in must depend only on the sequence of adds and removes. The most recently freed slot is
// reused first; with none free, a new slot is appended.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace matrvo {

template <class Id, class Item>
class HandlePool {
  public:
    // `id_name` names the id type in the message of a stale or null id.
    explicit HandlePool(std::string_view id_name) : id_name_(id_name) {}

    // A slot for a new item (default-constructed: either new or cleared by remove).
    Id add() {
        std::uint32_t slot;
        if (!free_.empty()) {
            slot = free_.back();
            free_.pop_back();
        } else {
            slot = static_cast<std::uint32_t>(slots_.size());
            slots_.emplace_back();
        }
        slots_[slot].alive = true;
        ++live_;
        return id_of(slot);
    }

    // Throws std::invalid_argument for a stale or null id. The item is cleared at once, so that
    // what it holds (a shape, a polygon) is released with it.
    void remove(Id id) {
        check(id);
        Slot& s = slots_[id.index - 1];
        s.alive = false;
        s.item = Item{};
        ++s.generation;
        free_.push_back(id.index - 1);
        --live_;
    }

    bool valid(Id id) const {
        return id.index != 0 && id.index <= slots_.size() && slots_[id.index - 1].alive &&
               slots_[id.index - 1].generation == id.generation;
    }

    // The item of a live id; throws std::invalid_argument for a stale or null one.
    Item& at(Id id) {
        check(id);
        return slots_[id.index - 1].item;
    }
    const Item& at(Id id) const {
        check(id);
        return slots_[id.index - 1].item;
    }

    // By slot (0 .. slot_count()), live or not.
    std::uint32_t slot_count() const { return static_cast<std::uint32_t>(slots_.size()); }
    bool live(std::uint32_t slot) const { return slots_[slot].alive; }
    Item& operator[](std::uint32_t slot) { return slots_[slot].item; }
    const Item& operator[](std::uint32_t slot) const { return slots_[slot].item; }
    Id id_of(std::uint32_t slot) const { return Id{slot + 1, slots_[slot].generation}; }
    static std::uint32_t slot_of(Id id) { return id.index - 1; }

    std::size_t live_count() const { return live_; }

  private:
    struct Slot {
        std::uint32_t generation = 1;
        bool alive = false;
        Item item;
    };

    void check(Id id) const {
        if (!valid(id))
            throw std::invalid_argument("invalid or stale " + id_name_ + " {" +
                                        std::to_string(id.index) + ", " +
                                        std::to_string(id.generation) + "}");
    }

    std::string id_name_;
    std::vector<Slot> slots_;
    std::vector<std::uint32_t> free_;
    std::size_t live_ = 0;
};

}  // namespace matrvo
