#include "ui/frame_size.hpp"

#include <charconv>

#include "matrvo/input_error.hpp"

namespace matrvo::ui {

std::pair<int, int> parse_frame_size(const std::string& text, const std::string& option) {
    // Decimal digits only (from_chars: no sign, no overflow into a wrapped int).
    int w = 0, h = 0;
    const char* end = text.data() + text.size();
    const auto [mid, ew] = std::from_chars(text.data(), end, w);
    const bool sep = ew == std::errc() && mid != end && (*mid == 'x' || *mid == 'X');
    const auto [last, eh] =
        sep ? std::from_chars(mid + 1, end, h) : std::from_chars_result{mid, ew};
    if (!sep || eh != std::errc() || last != end) {
        if (ew == std::errc::result_out_of_range || eh == std::errc::result_out_of_range)
            throw InputError("", option,
                             "width and height must be within 16..8192, got '" + text + "'");
        throw InputError("", option, "expected WxH, e.g. 1280x720, got '" + text + "'");
    }
    if (w < 16 || h < 16 || w > 8192 || h > 8192)
        throw InputError("", option,
                         "width and height must be within 16..8192, got '" + text + "'");
    return {w, h};
}

}  // namespace matrvo::ui
