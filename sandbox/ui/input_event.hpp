#pragma once
// One input event in screen pixels, the common currency of live SDL input, scripted sessions and
// recordings: all three drive the UI through the same path (Editor::feed).
#include <string>

#include "matrvo/types.hpp"

namespace matrvo::ui {

enum class InputKind { mouse_move, mouse_down, mouse_up, wheel, key_down, key_up, text };

struct InputEvent {
    InputKind kind = InputKind::mouse_move;
    Vec2 screen = Vec2::Zero();  // mouse events
    int button = 0;              // 0 left, 1 right, 2 middle
    double wheel = 0.0;          // + zooms in
    int key = 0;                 // SDL scancode
    bool ctrl = false, shift = false, alt = false;
    std::string text;  // UTF-8, text events
};

}  // namespace matrvo::ui
