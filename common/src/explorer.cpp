#include "cg/explorer.h"
#include "cg/image.h"
#include "cg/parallel.h"
#include "gl_window.h" // the window, the texture and the screenshot, shared with the viewer

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <optional>
#include <stdexcept>
#include <string>

namespace cg {

using namespace detail;

namespace {

Image checkedPicture(const ExplorerPicture& picture, int width, int height) {
    Image made = picture();
    if (made.width != width || made.height != height)
        throw std::invalid_argument("runExplorer: a picture of " + std::to_string(made.width) +
                                    "x" + std::to_string(made.height) + " after one of " +
                                    std::to_string(width) + "x" + std::to_string(height));
    return made;
}

} // namespace

void runExplorer(const std::string& title, const ExplorerPicture& picture,
                 const ExplorerControls& controls) {
    const WindowSettings settings = windowSettingsFromEnvironment();
    Image shown = picture(); // first, for the window's size
    if (shown.width < 1 || shown.height < 1)
        throw std::invalid_argument("runExplorer: the picture must be at least 1x1");
    const int width = shown.width, height = shown.height;
    int windowWidth = 0, windowHeight = 0;
    windowSizeFor(width, height, windowWidth, windowHeight);
    WindowKeys keys;
    GlWindow window(title, windowWidth, windowHeight, keys);
    std::optional<ImageQuad> quad(std::in_place, width, height); // freed before the window
    quad->upload(shown, Tile{0, 0, width, height});

    bool overlay = !settings.hideOverlay;
    int frames = 0;
    for (GLFWwindow* w = window.get();;) {
        glfwWaitEventsTimeout(1.0 / 60); // a frame at most every 1/60 s, sooner on input
        if (keys.toggleOverlay) overlay = !overlay, keys.toggleOverlay = false;
        const bool closing = glfwWindowShouldClose(w) || (settings.closeAfterFrames > 0 &&
                                                          ++frames >= settings.closeAfterFrames);
        int fbWidth = 0, fbHeight = 0, winWidth = 0, winHeight = 0;
        if (!frameSizes(w, fbWidth, fbHeight, winWidth, winHeight)) { // minimized
            if (closing) break;
            continue;
        }
        const Viewport vp = fitImage(width, height, fbWidth, fbHeight);
        drawPicture(*quad, vp, fbWidth, fbHeight, 0.0f, vp.w < width);

        int px = -1, py = -1;
        double cx = 0, cy = 0;
        glfwGetCursorPos(w, &cx, &cy);
        if (glfwGetWindowAttrib(w, GLFW_HOVERED) &&
            !pixelUnder(cx, cy, vp, width, height, fbWidth, fbHeight, winWidth, winHeight, px, py))
            px = py = -1;

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        bool changed = false;
        if (overlay) {
            ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
            ImGui::SetNextWindowBgAlpha(0.8f);
            ImGui::Begin("explorer", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
            if (px >= 0) {
                const glm::vec3 v = shown.rgb(px, py);
                ImGui::Text("pixel (%d, %d)  linear RGB %.4f %.4f %.4f", px, py, v.r, v.g, v.b);
            } else {
                ImGui::TextDisabled("pixel: point at the image");
            }
            if (controls) changed = controls();
            ImGui::TextDisabled("h: hide this   Esc or q: close");
            ImGui::End();
        }
        finishFrame(w, fbWidth, fbHeight, closing, settings);
        if (closing) break;
        if (changed) { // the next frame shows the new picture
            shown = checkedPicture(picture, width, height);
            quad->upload(shown, Tile{0, 0, width, height});
        }
    }
    quad.reset();
}

} // namespace cg
