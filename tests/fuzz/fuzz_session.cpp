// libFuzzer target: session script JSON -> parse and validate -> replay through the editor
// (docs/fuzzing.md). The replay drives the real Editor (ImGui widgets, scene tools, shortcuts,
// undo, the simulation runner) frame by frame like App::play, but builds ImGui frames without
// rendering them (no OSMesa: that would make one input take seconds). Bad scripts must be
// refused with InputError; any other exception or a sanitizer report is a crash.
#include <SDL_scancode.h>
#include <imgui.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "matrvo/input_error.hpp"
#include "ui/app.hpp"
#include "ui/document.hpp"
#include "ui/editor.hpp"
#include "ui/session.hpp"

namespace {

namespace fs = std::filesystem;
using matrvo::Vec2;
using namespace matrvo::ui;

constexpr int kWidth = 800;
constexpr int kHeight = 500;
constexpr long kMaxFrames = 150;  // per input: keeps one input within milliseconds

// Two sedans facing each other and a wall between them: selection, drags, goals, obstacles.
constexpr const char* kScenario = R"({"name": "fuzz", "params": {"max_neighbours": 4},
  "agents": [{"shape": "sedan", "position": [-10, 0], "goal": [10, 0]},
             {"shape": "pedestrian", "position": [10, 3], "heading": 3.14159, "goal": [-10, 3]}],
  "obstacles": [{"vertices": [[-1, -6], [1, -6], [1, -2], [-1, -2]]}]})";

fs::path g_dir;  // scratch directory: the scenario and anything a replay saves
ImFontAtlas* g_fonts = nullptr;

struct Stop {};  // the frame budget of this input is spent

class Replay {
  public:
    explicit Replay(Editor& editor) : editor_(editor) {}

    void frame(const std::vector<InputEvent>& events = {}) {
        if (frames_++ >= kMaxFrames) throw Stop{};
        ImGuiIO& io = ImGui::GetIO();
        for (int k : keys_up_) io.KeysDown[k] = false;
        if (!keys_up_.empty()) io.KeyCtrl = io.KeyShift = io.KeyAlt = false;
        keys_up_.clear();
        for (const InputEvent& e : events) apply(e);
        io.DisplaySize = ImVec2(kWidth, kHeight);
        io.DeltaTime = 1.0f / 30.0f;
        ImGui::NewFrame();
        editor_.set_pointer(mouse_);
        editor_.frame();
        ImGui::Render();
        (void)editor_.view();  // what the renderer would read
    }

    void play(const Session& session) {
        frame();
        for (std::size_t i = 0; i < session.steps.size(); ++i) {
            try {
                step(session.steps[i]);
            } catch (const std::runtime_error& e) {
                // App::play reports a widget that is not on screen as bad input.
                if (dynamic_cast<const matrvo::InputError*>(&e)) throw;
                throw matrvo::InputError(session.file, "/events/" + std::to_string(i), e.what());
            }
        }
    }

  private:
    static InputEvent ev(InputKind k, const Vec2& p, int button = 0) {
        InputEvent e;
        e.kind = k;
        e.screen = p;
        e.button = button;
        return e;
    }

    void apply(const InputEvent& e) {
        ImGuiIO& io = ImGui::GetIO();
        switch (e.kind) {
            case InputKind::mouse_move:
            case InputKind::mouse_down:
            case InputKind::mouse_up:
                mouse_ = e.screen;
                io.MousePos =
                    ImVec2(static_cast<float>(e.screen.x()), static_cast<float>(e.screen.y()));
                if (e.kind != InputKind::mouse_move)
                    io.MouseDown[e.button] = e.kind == InputKind::mouse_down;
                break;
            case InputKind::wheel:
                io.MouseWheel += static_cast<float>(e.wheel);
                break;
            case InputKind::key_down:
            case InputKind::key_up:
                if (e.key > 0 && e.key < 512) io.KeysDown[e.key] = e.kind == InputKind::key_down;
                io.KeyCtrl = e.ctrl;
                io.KeyShift = e.shift;
                io.KeyAlt = e.alt;
                break;
            case InputKind::text:
                io.AddInputCharactersUTF8(e.text.c_str());
                break;
        }
    }

    Vec2 resolve(const Target& t) const {
        switch (t.space) {
            case Target::Space::screen:
                return t.p;
            case Target::Space::scene:
                return editor_.camera().to_screen(t.p);
            case Target::Space::widget:
                if (const Rect* r = editor_.widget(t.widget)) return r->centre();
                throw std::runtime_error("no widget labelled '" + t.widget + "' is on screen");
            case Target::Space::none:
                break;
        }
        return mouse_;
    }

    void step(const SessionStep& s) {
        using K = SessionStep::Kind;
        if (s.at)
            while (frames_ / 30.0 < *s.at) frame();
        switch (s.kind) {
            case K::move:
                frame({ev(InputKind::mouse_move, resolve(s.target))});
                break;
            case K::press:
            case K::release: {
                const Vec2 p = resolve(s.target);
                if (s.target.space != Target::Space::none) frame({ev(InputKind::mouse_move, p)});
                frame({ev(s.kind == K::press ? InputKind::mouse_down : InputKind::mouse_up, p,
                          s.button)});
                frame();
                break;
            }
            case K::click: {
                const Vec2 p = resolve(s.target);
                frame({ev(InputKind::mouse_move, p)});
                frame({ev(InputKind::mouse_down, p, s.button)});
                frame({ev(InputKind::mouse_up, p, s.button)});
                frame();
                break;
            }
            case K::drag: {
                const Vec2 a = resolve(s.target);
                frame({ev(InputKind::mouse_move, a)});
                frame({ev(InputKind::mouse_down, a, s.button)});
                const Vec2 b = resolve(s.to);
                for (int k = 1; k <= s.steps; ++k)
                    frame({ev(InputKind::mouse_move, a + (b - a) * (double(k) / s.steps))});
                frame({ev(InputKind::mouse_up, b, s.button)});
                break;
            }
            case K::wheel: {
                if (s.target.space != Target::Space::none)
                    frame({ev(InputKind::mouse_move, resolve(s.target))});
                InputEvent e = ev(InputKind::wheel, mouse_);
                e.wheel = s.amount;
                frame({e});
                break;
            }
            case K::key: {
                InputEvent e;
                e.kind = InputKind::key_down;
                e.key = s.key;
                e.ctrl = s.ctrl;
                e.shift = s.shift;
                e.alt = s.alt;
                frame({e});
                keys_up_.push_back(s.key);
                frame();
                break;
            }
            case K::text: {
                InputEvent e;
                e.kind = InputKind::text;
                e.text = s.text;
                frame({e});
                break;
            }
            case K::wait: {
                const double n = s.frames + std::round(s.amount * 30.0);
                for (double k = 0; k < n; ++k) frame();
                break;
            }
            case K::screenshot:
                frame();
                break;  // nothing is rendered
            case K::save:
                // Whatever path the script names, a replay here writes into the scratch directory.
                (void)editor_.save((g_dir / "saved.json").string());
                frame();
                break;
        }
    }

    Editor& editor_;
    long frames_ = 0;
    std::vector<int> keys_up_;
    Vec2 mouse_ = Vec2(-1, -1);
};

void setup_io() {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    // The same key map as the application (keys are SDL scancodes).
    const std::pair<ImGuiKey, SDL_Scancode> keys[] = {{ImGuiKey_Tab, SDL_SCANCODE_TAB},
                                                      {ImGuiKey_LeftArrow, SDL_SCANCODE_LEFT},
                                                      {ImGuiKey_RightArrow, SDL_SCANCODE_RIGHT},
                                                      {ImGuiKey_UpArrow, SDL_SCANCODE_UP},
                                                      {ImGuiKey_DownArrow, SDL_SCANCODE_DOWN},
                                                      {ImGuiKey_PageUp, SDL_SCANCODE_PAGEUP},
                                                      {ImGuiKey_PageDown, SDL_SCANCODE_PAGEDOWN},
                                                      {ImGuiKey_Home, SDL_SCANCODE_HOME},
                                                      {ImGuiKey_End, SDL_SCANCODE_END},
                                                      {ImGuiKey_Insert, SDL_SCANCODE_INSERT},
                                                      {ImGuiKey_Delete, SDL_SCANCODE_DELETE},
                                                      {ImGuiKey_Backspace, SDL_SCANCODE_BACKSPACE},
                                                      {ImGuiKey_Space, SDL_SCANCODE_SPACE},
                                                      {ImGuiKey_Enter, SDL_SCANCODE_RETURN},
                                                      {ImGuiKey_Escape, SDL_SCANCODE_ESCAPE},
                                                      {ImGuiKey_KeyPadEnter, SDL_SCANCODE_KP_ENTER},
                                                      {ImGuiKey_A, SDL_SCANCODE_A},
                                                      {ImGuiKey_C, SDL_SCANCODE_C},
                                                      {ImGuiKey_V, SDL_SCANCODE_V},
                                                      {ImGuiKey_X, SDL_SCANCODE_X},
                                                      {ImGuiKey_Y, SDL_SCANCODE_Y},
                                                      {ImGuiKey_Z, SDL_SCANCODE_Z}};
    for (const auto& [k, sc] : keys) io.KeyMap[k] = sc;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    g_dir = fs::temp_directory_path() / ("matrvo_fuzz_session_" + std::to_string(::getpid()));
    fs::create_directories(g_dir);
    // A script may type a file name into the editor's save field: keep such files here.
    fs::current_path(g_dir);
    g_fonts = new ImFontAtlas();
    g_fonts->AddFontDefault();
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    g_fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    Session session;
    try {
        session = parse_session(text, "fuzz_session.json");
    } catch (const matrvo::InputError&) {
        return 0;
    }
    const fs::path scenario = g_dir / "scene.json";
    std::ofstream(scenario, std::ios::trunc) << kScenario;  // a previous replay may have saved it

    ImGuiContext* ctx = ImGui::CreateContext(g_fonts);
    ImGui::SetCurrentContext(ctx);
    setup_io();
    try {
        auto doc = std::make_unique<Document>(scenario, default_shapes_dir());
        Editor editor(std::move(doc), kWidth, kHeight, 1);
        editor.fit_view();
        Replay replay(editor);
        try {
            replay.play(session);
        } catch (const Stop&) {
        } catch (const matrvo::InputError&) {
        }
    } catch (...) {
        ImGui::DestroyContext(ctx);
        throw;
    }
    ImGui::DestroyContext(ctx);
    return 0;
}
