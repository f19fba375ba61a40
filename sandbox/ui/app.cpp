#include "ui/app.hpp"

#include <GL/gl.h>
#include <SDL.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>

#include "geometry/atomic_file.hpp"
#include "matrvo/input_error.hpp"
#include "render/gl_context.hpp"
#include "render/imgui_renderer.hpp"
#include "render/png_writer.hpp"
#include "render/scene_renderer.hpp"
#include "render/shader.hpp"
#include "shipped_dirs.hpp"

namespace matrvo::ui {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

ImGuiContext* ctx(void* p) {
    return static_cast<ImGuiContext*>(p);
}

bool display_available() {
    const char* drv = std::getenv("SDL_VIDEODRIVER");
    if (drv && std::string(drv) == "dummy") return false;
    const char* x = std::getenv("DISPLAY");
    const char* wl = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (wl && *wl);
}

void setup_imgui(int width, int height) {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // fixed layout: sessions replay identically
    io.LogFilename = nullptr;
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DeltaTime = 1.0f / 30.0f;
    const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    if (FILE* f = std::fopen(font, "rb")) {
        std::fclose(f);
        io.Fonts->AddFontFromFileTTF(font, 15.0f);
    } else {
        io.Fonts->AddFontDefault();  // fonts-dejavu-core missing: ImGui's built-in font
    }
    // Keys are SDL scancodes, the same numbers sessions and recordings use.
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
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 0.0f;
    ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w = 0.94f;
}

}  // namespace

std::filesystem::path default_shapes_dir() {
    return shipped_shapes_dir();
}

App::App(const AppOptions& o) : options_(o) {
    if (options_.shapes_dir.empty()) options_.shapes_dir = default_shapes_dir();
    if (options_.shader_dir.empty()) options_.shader_dir = render::default_shader_dir();
    // Load the scenario first: bad input is reported before any window appears.
    auto doc = std::make_unique<Document>(options_.scenario, options_.shapes_dir);

    const bool want_window = !options_.headless && display_available();
    if (!want_window) SDL_SetHint(SDL_HINT_VIDEODRIVER, "dummy");
    if (SDL_InitSubSystem(SDL_INIT_VIDEO) == 0) {
        sdl_ = true;
        if (want_window) {
            // No OpenGL on SDL's side at all: frames come from OSMesa and are copied into the
            // window by SDL's software renderer. An SDL OpenGL renderer (SDL's default choice)
            // loads the system libGL/GLX driver into the process next to libOSMesa and crashes
            // in it on the first present (seen under Xvfb); the window framebuffer must not
            // be GL-backed either.
            SDL_SetHint(SDL_HINT_RENDER_DRIVER, "software");
            SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
            SDL_Window* w = SDL_CreateWindow("MATRVO Sandbox", SDL_WINDOWPOS_CENTERED,
                                             SDL_WINDOWPOS_CENTERED, o.width, o.height, 0);
            SDL_Renderer* r = w ? SDL_CreateRenderer(w, -1, SDL_RENDERER_SOFTWARE) : nullptr;
            SDL_Texture* t = r ? SDL_CreateTexture(r, SDL_PIXELFORMAT_ABGR8888,
                                                   SDL_TEXTUREACCESS_STREAMING, o.width, o.height)
                               : nullptr;
            if (t) {
                window_ = w;
                renderer_ = r;
                texture_ = t;
                SDL_StartTextInput();
            } else {
                std::cerr << "note: cannot open a window (" << SDL_GetError()
                          << "); running off-screen\n";
                if (r) SDL_DestroyRenderer(r);
                if (w) SDL_DestroyWindow(w);
            }
        }
    }
    gl_ = std::make_unique<render::GlContext>(o.width, o.height);
    imgui_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(ctx(imgui_));
    setup_imgui(o.width, o.height);
    scene_ = std::make_unique<render::SceneRenderer>(options_.shader_dir);
    ui_ = std::make_unique<render::ImguiRenderer>(options_.shader_dir);
    editor_ = std::make_unique<Editor>(std::move(doc), o.width, o.height, o.threads);
    editor_->set_show_panels(o.panels);
    editor_->fit_view();
}

App::~App() {
    gl_->make_current();
    ImGui::SetCurrentContext(ctx(imgui_));
    editor_.reset();
    ui_.reset();
    scene_.reset();
    ImGui::DestroyContext(ctx(imgui_));
    gl_.reset();
    if (texture_) SDL_DestroyTexture(static_cast<SDL_Texture*>(texture_));
    if (renderer_) SDL_DestroyRenderer(static_cast<SDL_Renderer*>(renderer_));
    if (window_) SDL_DestroyWindow(static_cast<SDL_Window*>(window_));
    if (sdl_) SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

void App::apply(const InputEvent& e) {
    ImGuiIO& io = ImGui::GetIO();
    switch (e.kind) {
        case InputKind::mouse_move:
            mouse_ = e.screen;
            io.MousePos =
                ImVec2(static_cast<float>(e.screen.x()), static_cast<float>(e.screen.y()));
            break;
        case InputKind::mouse_down:
        case InputKind::mouse_up:
            mouse_ = e.screen;
            io.MousePos =
                ImVec2(static_cast<float>(e.screen.x()), static_cast<float>(e.screen.y()));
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

FrameTiming App::frame(const std::vector<InputEvent>& events) {
    const auto t0 = Clock::now();
    gl_->make_current();
    ImGui::SetCurrentContext(ctx(imgui_));
    ImGuiIO& io = ImGui::GetIO();
    for (int k : keys_up_) io.KeysDown[k] = false;
    if (!keys_up_.empty()) io.KeyCtrl = io.KeyShift = io.KeyAlt = false;
    keys_up_.clear();
    for (const InputEvent& e : events) apply(e);
    io.DisplaySize =
        ImVec2(static_cast<float>(options_.width), static_cast<float>(options_.height));
    io.DeltaTime = 1.0f / 30.0f;

    ImGui::NewFrame();
    editor_->set_pointer(mouse_);
    editor_->frame();
    ImGui::Render();
    const auto t1 = Clock::now();
    FrameTiming t;
    scene_->render(editor_->view(), editor_->camera());
    glFinish();
    t.scene_ms = ms_since(t1);
    const auto t2 = Clock::now();
    ui_->render(ImGui::GetDrawData(), options_.width, options_.height);
    glFinish();
    t.build_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    t.ui_ms = ms_since(t2) + t.build_ms;
    ++frames_;
    if (on_frame_) on_frame_();
    if (window_) present();
    t.total_ms = ms_since(t0);
    return t;
}

const std::vector<std::uint8_t>& App::pixels() {
    return gl_->read_rgba();
}

void App::screenshot(const std::filesystem::path& file, std::string_view field) {
    render::write_png(file, pixels(), options_.width, options_.height, field);
}

std::filesystem::path App::session_output(const Session& session, const std::string& name,
                                          const std::string& where) const {
    namespace fs = std::filesystem;
    // The script's paths are relative without ".." (parse_session); what remains is a symbolic
    // link inside out_dir that points elsewhere.
    std::error_code ec1, ec2;
    const fs::path base = fs::weakly_canonical(fs::absolute(options_.out_dir), ec1);
    const fs::path file = fs::weakly_canonical(fs::absolute(options_.out_dir / name), ec2);
    if (ec1 || ec2 || base.empty())
        throw InputError(session.file, where,
                         name + ": cannot resolve the path: " + (ec1 ? ec1 : ec2).message());
    const auto [b, f] = std::mismatch(base.begin(), base.end(), file.begin(), file.end());
    if (b != base.end() || f == file.end())
        throw InputError(session.file, where,
                         name + " resolves to " + file.string() + ", outside --out " +
                             options_.out_dir.string() + "; refusing to write there");
    refuse_overwriting(file, session.file, where);
    return file;
}

void App::present() {
    const auto& px = pixels();
    auto* tex = static_cast<SDL_Texture*>(texture_);
    auto* ren = static_cast<SDL_Renderer*>(renderer_);
    SDL_UpdateTexture(tex, nullptr, px.data(), options_.width * 4);
    SDL_RenderClear(ren);
    SDL_RenderCopy(ren, tex, nullptr, nullptr);
    SDL_RenderPresent(ren);
}

Vec2 App::resolve(const Target& t) const {
    switch (t.space) {
        case Target::Space::screen:
            return t.p;
        case Target::Space::scene:
            return editor_->camera().to_screen(t.p);
        case Target::Space::widget:
            if (const Rect* r = editor_->widget(t.widget)) return r->centre();
            throw std::runtime_error("no widget labelled '" + t.widget + "' is on screen");
        case Target::Space::none:
            break;
    }
    return mouse_;
}

int App::play(const Session& session, std::ostream& log, std::ostream& errors) {
    int failures = 0;
    if (frames_ == 0) frame();  // a first frame so that widgets have positions
    auto ev = [](InputKind k, const Vec2& p, int button = 0) {
        InputEvent e;
        e.kind = k;
        e.screen = p;
        e.button = button;
        return e;
    };
    for (std::size_t i = 0; i < session.steps.size(); ++i) {
        const SessionStep& s = session.steps[i];
        const std::string where = "/events/" + std::to_string(i);
        const int failed_before = editor_->save_failures();
        try {
            if (s.at)
                while (time() < *s.at) frame();
            using K = SessionStep::Kind;
            switch (s.kind) {
                case K::move:
                    frame({ev(InputKind::mouse_move, resolve(s.target))});
                    break;
                case K::press:
                case K::release: {
                    const Vec2 p = resolve(s.target);
                    if (s.target.space != Target::Space::none)
                        frame({ev(InputKind::mouse_move, p)});
                    frame({ev(s.kind == K::press ? InputKind::mouse_down : InputKind::mouse_up, p,
                              s.button)});
                    frame();  // settle (see click)
                    break;
                }
                case K::click: {
                    // Three frames: hover, press, release (ImGui needs to see each state).
                    const Vec2 p = resolve(s.target);
                    frame({ev(InputKind::mouse_move, p)});
                    frame({ev(InputKind::mouse_down, p, s.button)});
                    frame({ev(InputKind::mouse_up, p, s.button)});
                    // A popup opened by this click is placed on its second frame: settle, so
                    // that the next step finds its widgets where they are drawn.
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
                    const long n = s.frames + static_cast<long>(std::lround(s.amount * 30.0));
                    for (long k = 0; k < n; ++k) frame();
                    break;
                }
                case K::screenshot: {
                    frame();  // panels show the state after the last action
                    const auto file = session_output(session, s.text + ".png", where + "/name");
                    refuse_overwriting(file, options_.scenario, where + "/name");
                    screenshot(file, where + "/name");
                    log << "screenshot " << (options_.out_dir / (s.text + ".png")).string() << "\n";
                    break;
                }
                case K::save: {
                    std::string target;  // empty: the scenario's own file
                    bool refused = false;
                    if (!s.text.empty()) {
                        try {
                            session_output(session, s.text, where + "/path");
                            target = (options_.out_dir / s.text).string();
                        } catch (const InputError& e) {
                            errors << "error: save refused: " << e.what() << "\n";
                            ++failures;
                            refused = true;
                        }
                    }
                    if (!refused && editor_->save(target)) log << editor_->status() << "\n";
                    frame();
                    break;
                }
            }
        } catch (const std::runtime_error& e) {
            if (dynamic_cast<const InputError*>(&e)) throw;
            throw InputError(session.file, where, e.what());
        }
        // A failed save, whether a save step, the Save button or Ctrl+S asked for it.
        if (const int n = editor_->save_failures() - failed_before; n > 0) {
            errors << "error: " << session.file << ": " << where << ": " << editor_->status()
                   << "\n";
            failures += n;
        }
    }
    return failures;
}

void App::run_window(const std::optional<std::filesystem::path>& record, long max_frames) {
    if (!window_) return;
    SessionRecorder rec;
    std::vector<InputEvent> queue;
    const auto start = Clock::now();
    int shots = 0;
    bool quit = false;
    // On quit, the input that came before it is still applied (a Ctrl+S just before Ctrl+Q saves).
    for (long n = 0; !(quit && queue.empty()) && (max_frames < 0 || n < max_frames); ++n) {
        SDL_Event ev;
        while (!quit && SDL_PollEvent(&ev)) {
            InputEvent e;
            const SDL_Keymod mods = SDL_GetModState();
            e.ctrl = mods & KMOD_CTRL;
            e.shift = mods & KMOD_SHIFT;
            e.alt = mods & KMOD_ALT;
            switch (ev.type) {
                case SDL_QUIT:
                    quit = true;
                    continue;
                case SDL_MOUSEMOTION:
                    e.kind = InputKind::mouse_move;
                    e.screen = Vec2(ev.motion.x, ev.motion.y);
                    break;
                case SDL_MOUSEBUTTONDOWN:
                case SDL_MOUSEBUTTONUP:
                    e.kind = ev.type == SDL_MOUSEBUTTONDOWN ? InputKind::mouse_down
                                                            : InputKind::mouse_up;
                    e.screen = Vec2(ev.button.x, ev.button.y);
                    e.button = ev.button.button == SDL_BUTTON_LEFT    ? 0
                               : ev.button.button == SDL_BUTTON_RIGHT ? 1
                                                                      : 2;
                    break;
                case SDL_MOUSEWHEEL:
                    e.kind = InputKind::wheel;
                    e.wheel = ev.wheel.y;
                    e.screen = mouse_;
                    break;
                case SDL_KEYDOWN:
                case SDL_KEYUP:
                    if (ev.key.keysym.scancode == SDL_SCANCODE_Q &&
                        (ev.key.keysym.mod & KMOD_CTRL)) {
                        // Ctrl+Q: as closing the window.
                        quit = quit || ev.type == SDL_KEYDOWN;
                        continue;
                    }
                    if (ev.key.keysym.scancode == SDL_SCANCODE_F12 && ev.type == SDL_KEYDOWN) {
                        const std::string name = "shot_" + std::to_string(shots++);
                        screenshot(options_.out_dir / (name + ".png"));
                        rec.add_screenshot(
                            name, std::chrono::duration<double>(Clock::now() - start).count());
                        continue;
                    }
                    e.kind = ev.type == SDL_KEYDOWN ? InputKind::key_down : InputKind::key_up;
                    e.key = ev.key.keysym.scancode;
                    // The modifiers of this event: SDL_GetModState() is the state after every
                    // queued event, so a quick Ctrl+S would arrive without its Ctrl.
                    e.ctrl = ev.key.keysym.mod & KMOD_CTRL;
                    e.shift = ev.key.keysym.mod & KMOD_SHIFT;
                    e.alt = ev.key.keysym.mod & KMOD_ALT;
                    break;
                case SDL_TEXTINPUT:
                    e.kind = InputKind::text;
                    e.text = ev.text.text;
                    break;
                default:
                    continue;
            }
            queue.push_back(e);
        }
        // ImGui 1.86 samples button and key state once per frame: apply events up to the first
        // button or key change, keep the rest for the next frame, so that fast clicks and key
        // taps (down and up in one poll) are not lost.
        std::vector<InputEvent> now;
        std::size_t used = 0;
        for (; used < queue.size(); ++used) {
            now.push_back(queue[used]);
            const auto k = queue[used].kind;
            if (k == InputKind::mouse_down || k == InputKind::mouse_up ||
                k == InputKind::key_down || k == InputKind::key_up) {
                ++used;
                break;
            }
        }
        queue.erase(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(used));
        const double t = std::chrono::duration<double>(Clock::now() - start).count();
        for (const InputEvent& e : now) rec.add(e, t);
        const int failed_before = editor_->save_failures();
        frame(now);
        if (editor_->save_failures() > failed_before)
            std::cerr << "error: " << editor_->status() << "\n";
        SDL_Delay(5);
    }
    if (record) rec.save(*record);
}

}  // namespace matrvo::ui
