#pragma once
// Bytes that vectors hold (capacity, not size): what memory reports count as allocated. One
// helper for every memory_bytes() of the engine.
#include <cstddef>
#include <vector>

namespace matrvo {

template <class... T>
std::size_t held_bytes(const std::vector<T>&... v) {
    return ((v.capacity() * sizeof(T)) + ... + std::size_t{0});
}

}  // namespace matrvo
