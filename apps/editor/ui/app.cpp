// One frame, in order:
//   events          glfwPollEvents (or a short wait while nothing plays)
//   simulation      a script's command, or Editor::update(wall time)
//   windows         ImGui: shortcuts, menu bar, every window (the viewport
//                   renders the scene into its texture as it is built), popups
//   draw            ImGui's draw data into the back buffer
//   script          a screenshot reads the back buffer back
//   present         swap, window title

#include "app.hpp"

#include <iostream>
#include <memory>
#include <string>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <epoxy/gl.h>
#include <imgui.h>

#include "context.hpp"
#include "file_actions.hpp"
#include "look_previews.hpp"
#include "script_runner.hpp"
#include "viewport_window.hpp"
#include "windows.hpp"

namespace mote::editor::ui {
namespace {

void print_glfw_error(int code, const char* description) {
    std::cerr << "mote-editor: GLFW error " << code << ": " << description << "\n";
}

/// Whether anything moves on its own, so the loop must not wait for events.
void style() {
    ImGui::StyleColorsDark();
    ImGuiStyle& s = ImGui::GetStyle();
    s.WindowRounding = 3.0f;
    s.FrameRounding = 2.0f;
    s.GrabRounding = 2.0f;
    s.WindowBorderSize = 1.0f;
    s.ItemSpacing.y = 3.0f;
}

void draw_windows(Context& c, Viewport& viewport) {
    shortcuts(c);
    menu_bar(c);
    hierarchy_window(c);
    viewport.draw(c);
    playback_window(c);
    timeline_window(c);
    workspace_window(c);
    profiler_window(c);
    physics_settings_window(c);
    status_bar(c);
    if (c.ui.windows.imgui_demo) ImGui::ShowDemoWindow(&c.ui.windows.imgui_demo);
    file_popups(c);
    // Safety net for gestures whose widget reports no deactivation (a
    // colour picker's popup): once nothing is held, the undo step is done.
    if (!ImGui::IsAnyItemActive()) c.editor.seal();
}

class Window {
public:
    static std::unique_ptr<Window> create(int width, int height, bool vsync) {
        glfwSetErrorCallback(print_glfw_error);
        if (!glfwInit()) {
            std::cerr << "mote-editor: cannot start GLFW (is there a display? under CI, run it in xvfb-run)\n";
            return nullptr;
        }
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        GLFWwindow* handle = glfwCreateWindow(width, height, "mote-editor", nullptr, nullptr);
        if (handle == nullptr) {
            std::cerr << "mote-editor: cannot open a " << width << "x" << height << " window with OpenGL 3.3 core\n";
            glfwTerminate();
            return nullptr;
        }
        glfwMakeContextCurrent(handle);
        glfwSwapInterval(vsync ? 1 : 0);
        return std::unique_ptr<Window>(new Window(handle));
    }
    ~Window() {
        glfwDestroyWindow(handle_);
        glfwTerminate();
    }
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;
    GLFWwindow* handle() const { return handle_; }

private:
    explicit Window(GLFWwindow* handle) : handle_(handle) {}
    GLFWwindow* handle_;
};

/// Dear ImGui's context and its two backends, for the life of the window.
class ImGuiSession {
public:
    explicit ImGuiSession(GLFWwindow* window) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // the layout comes from layout.cpp, the same every run
        style();
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 330 core");
    }
    ~ImGuiSession() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;
};

int loop(GLFWwindow* window, Context& c, Viewport& viewport, ScriptRunner& script) {
    std::string title;
    double last = glfwGetTime();
    double since_poll = 0.0;
    ImVec2 display{0.0f, 0.0f};
    while (true) {
        if (script.active() || c.editor.advancing()) {
            glfwPollEvents();
        } else {
            glfwWaitEventsTimeout(0.05);  // idle: redraw on input, and often enough to poll files
        }
        if (glfwWindowShouldClose(window)) {
            glfwSetWindowShouldClose(window, GLFW_FALSE);  // the question may say Cancel
            if (script.active()) break;
            file_quit(c);
        }
        const double now = glfwGetTime();
        c.ui.frame_ms = (now - last) * 1000.0;
        if (script.active()) {
            // The simulation follows the script, not the clock; files are
            // still watched on the clock.
            script.before_frame(c);
            since_poll += now - last;
            if (since_poll >= c.editor.poll_interval) {
                since_poll = 0.0;
                c.editor.poll_files();
            }
        } else {
            c.editor.update(now - last);
        }
        last = now;

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        const ImVec2 size = ImGui::GetIO().DisplaySize;
        if (size.x != display.x || size.y != display.y) c.ui.reset_layout = true;  // the window was resized
        display = size;
        draw_windows(c, viewport);
        c.ui.reset_layout = false;
        ImGui::Render();

        int width = 0;
        int height = 0;
        glfwGetFramebufferSize(window, &width, &height);
        glViewport(0, 0, width, height);
        glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        const float scale = size.x > 0.0f ? static_cast<float>(width) / size.x : 1.0f;
        script.after_frame(c, width, height, scale);
        glfwSwapBuffers(window);

        if (const std::string now_title = c.editor.title(); now_title != title) {
            title = now_title;
            glfwSetWindowTitle(window, title.c_str());
        }
        if (c.ui.quit || script.quit()) break;
    }
    return script.exit_code();
}

}  // namespace

int run_app(const AppOptions& options) {
    const bool scripted = options.script.has_value();
    std::unique_ptr<Window> window = Window::create(options.width, options.height, !scripted);
    if (!window) return 1;
    ImGuiSession imgui(window->handle());
    std::string error;
    std::unique_ptr<Viewport> viewport = Viewport::create(&error);
    if (!viewport) {
        std::cerr << "mote-editor: cannot draw the scene: " << error << "\n";
        return 1;
    }

    Editor editor;
    RecentFiles recent(RecentFiles::default_store());
    recent.load();
    UiState state;
    state.workspace_tab = options.workspace_tab;
    std::unique_ptr<LookPreviews> previews = LookPreviews::create(&error);
    if (!previews) std::cerr << "mote-editor: no emitter preview: " << error << "\n";
    Context context{editor, recent, state, previews.get()};
    if (!options.file.empty()) {
        if (!editor.open(options.file, &error)) {
            std::cerr << "mote-editor: cannot open " << options.file.string() << ":\n" << error << "\n";
            if (scripted) return 1;
        } else if (!scripted) {
            recent.add(options.file);
        }
    }
    ScriptRunner script(scripted ? *options.script : std::vector<ScriptCommand>{});
    return loop(window->handle(), context, *viewport, script);
}

}  // namespace mote::editor::ui
