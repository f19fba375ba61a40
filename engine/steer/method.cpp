#include "matrvo/method.hpp"

#include <array>

namespace matrvo {

namespace {
constexpr std::array<Method, 4> kMethods{Method::orca, Method::ervo, Method::matrvo,
                                         Method::matrvo_pre};
}  // namespace

std::string_view method_name(Method m) {
    switch (m) {
        case Method::orca:
            return "orca";
        case Method::ervo:
            return "ervo";
        case Method::matrvo:
            return "matrvo";
        case Method::matrvo_pre:
            return "matrvo-pre";
    }
    return "unknown";
}

std::optional<Method> parse_method(std::string_view name) {
    for (Method m : kMethods)
        if (method_name(m) == name) return m;
    return std::nullopt;
}

std::span<const Method> all_methods() {
    return kMethods;
}

std::string method_names() {
    std::string s;
    for (Method m : kMethods) {
        if (!s.empty()) s += ", ";
        s += method_name(m);
    }
    return s;
}

}  // namespace matrvo
