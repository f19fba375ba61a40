#pragma once
// "WxH" frame sizes for --size options.
#include <string>
#include <utility>

namespace matrvo::ui {

// Throws InputError(field = option) for anything but two integers 16..8192 joined by 'x'.
std::pair<int, int> parse_frame_size(const std::string& text, const std::string& option = "--size");

}  // namespace matrvo::ui
