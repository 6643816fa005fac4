#include "cg/gl_live.h"

#include "cg/image.h"
#include "cg/parallel.h"
#include "gl_window.h" // the window, the image quad and the screenshot, shared with the viewer

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>

namespace cg::gl {

using namespace cg::detail;

void runLiveWindow(const std::string& title, int width, int height,
                   const std::function<LiveLab()>& setup) {
    const WindowSettings settings = windowSettingsFromEnvironment();
    int windowWidth = 0, windowHeight = 0;
    windowSizeFor(width, height, windowWidth, windowHeight);
    WindowKeys keys;
    GlWindow window(title, windowWidth, windowHeight, keys);
    // GL objects, destroyed before the window (members of this scope, declared after it).
    ImageQuad quad(width, height);
    RenderTarget target(width, height, true); // with an id buffer, for click-to-pick
    LiveLab lab = setup();

    using Clock = std::chrono::steady_clock;
    const Clock::time_point opened = Clock::now();
    bool overlay = !settings.hideOverlay;
    double frameMs = 0; // smoothed time to draw a frame (and wait for the GPU to finish it)
    for (int frames = 0;;) {
        GLFWwindow* w = window.get();
        glfwPollEvents();
        if (keys.toggleOverlay) overlay = !overlay, keys.toggleOverlay = false;
        const bool closing = glfwWindowShouldClose(w) || (settings.closeAfterFrames > 0 &&
                                                          ++frames >= settings.closeAfterFrames);
        int fbWidth = 0, fbHeight = 0, winWidth = 0, winHeight = 0;
        if (!frameSizes(w, fbWidth, fbHeight, winWidth, winHeight)) { // minimized
            if (closing) break;
            glfwWaitEventsTimeout(0.1);
            continue;
        }
        const Viewport vp = fitImage(width, height, fbWidth, fbHeight);

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        const ImGuiIO& io = ImGui::GetIO();
        if (overlay) {
            ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
            ImGui::SetNextWindowBgAlpha(0.8f);
            ImGui::Begin(title.c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize);
            if (lab.controls) lab.controls();
            if (lab.status) {
                const std::string line = lab.status();
                if (!line.empty()) ImGui::TextWrapped("%s", line.c_str());
            }
            ImGui::Text("%d x %d   %.2f ms per frame", width, height, frameMs);
            ImGui::TextDisabled("h: hide this   Esc or q: close");
            ImGui::End();
        }
        LiveInput input;
        input.seconds = std::chrono::duration<double>(Clock::now() - opened).count();
        int px = 0, py = 0;
        if (ImGui::IsMousePosValid() && !io.WantCaptureMouse &&
            ImGui::IsMouseClicked(ImGuiMouseButton_Left) &&
            pixelUnder(io.MousePos.x, io.MousePos.y, vp, width, height, fbWidth, fbHeight, winWidth,
                       winHeight, px, py))
            input.click = glm::ivec2(px, py);
        if (ImGui::IsMousePosValid() && !io.WantCaptureMouse &&
            ImGui::IsMouseClicked(ImGuiMouseButton_Right) &&
            pixelUnder(io.MousePos.x, io.MousePos.y, vp, width, height, fbWidth, fbHeight, winWidth,
                       winHeight, px, py))
            input.rightClick = glm::ivec2(px, py);
        if (ImGui::IsMousePosValid() && !io.WantCaptureMouse && winWidth > 0 && winHeight > 0) {
            // As pixelUnder counts, without the floor and the bounds.
            const double fx = double(io.MousePos.x) * fbWidth / winWidth;
            const double fy = double(io.MousePos.y) * fbHeight / winHeight;
            const double top = fbHeight - (vp.y + vp.h);
            input.pointer = glm::dvec2((fx - vp.x) / vp.w * width, (fy - top) / vp.h * height);
            input.leftDown = ImGui::IsMouseDown(ImGuiMouseButton_Left);
            input.rightDown = ImGui::IsMouseDown(ImGuiMouseButton_Right);
        }

        const Clock::time_point start = Clock::now();
        target.bind();
        lab.draw(target, input);
        glFinish(); // so the time is the GPU's too, not only the calls'
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        frameMs = frameMs == 0 ? ms : 0.9 * frameMs + 0.1 * ms;
        quad.copyFrom(target); // on the GPU: no read-back
        glBindFramebuffer(GL_FRAMEBUFFER, 0);

        glDisable(GL_DEPTH_TEST); // the lab's state, not the window's
        glDisable(GL_CULL_FACE);
        drawPicture(quad, vp, fbWidth, fbHeight, 0.0f, vp.w < width);
        finishFrame(w, fbWidth, fbHeight, closing, settings);
        if (closing) break;
    }
}

// Through an RGBA float texture (RGB32F need not be renderable in GL 3.3) attached to a
// framebuffer of its own, flipped to GL's bottom-up rows by the blit.
void showImage(const Image& picture, const RenderTarget& target) {
    std::vector<float> rgba(std::size_t(picture.width) * std::size_t(picture.height) * 4, 1.0f);
    for (int y = 0; y < picture.height; ++y)
        for (int x = 0; x < picture.width; ++x) {
            const glm::vec3 c = picture.rgb(x, y);
            float* p = &rgba[(std::size_t(y) * std::size_t(picture.width) + std::size_t(x)) * 4];
            p[0] = c.r, p[1] = c.g, p[2] = c.b;
        }
    GLuint texture = 0, framebuffer = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, picture.width, picture.height, 0, GL_RGBA, GL_FLOAT,
                 rgba.data());
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer());
    const GLenum colour = GL_COLOR_ATTACHMENT0; // not the id buffer: floats cannot blit into it
    glDrawBuffers(1, &colour);
    glBlitFramebuffer(0, 0, picture.width, picture.height, 0, target.height(), target.width(), 0,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteTextures(1, &texture);
    target.bind(); // its draw buffers as they were
}

} // namespace cg::gl
