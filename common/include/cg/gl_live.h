// A live OpenGL window for the shader labs (their --window flag): the lab draws each frame into
// a render target with its own GL code, the window shows it (sRGB-encoded, as the PNG the lab
// writes), and an ImGui overlay holds the lab's sliders. The same drawing code runs headless in
// the tests (cg/gl.h, Context::headless); only the context differs.
// Library `cg_viewer` (GLFW, Dear ImGui); GL through libepoxy.
#pragma once
#include "cg/gl.h"

#include <functional>
#include <glm/vec2.hpp>
#include <optional>
#include <string>

namespace cg::gl {

// What the window tells a frame.
struct LiveInput {
    std::optional<glm::ivec2> click; // a left click on the picture this frame: pixel, row 0 top
    double seconds = 0;              // since the window opened
    // For drags (lab 21's manipulators): where the pointer is, in the picture's pixels as a
    // continuous position ((0, 0) its top left corner, x right, y down; beyond its edges too,
    // so a drag may leave the picture), unless the pointer is off the window or over the
    // overlay; and which buttons are held this frame (false over the overlay).
    std::optional<glm::dvec2> pointer;
    bool leftDown = false, rightDown = false;
    std::optional<glm::ivec2> rightClick; // a right click on the picture this frame
};

// A lab inside the window, made by the setup function once the window's context is current.
struct LiveLab {
    // Draws one frame into the target (width x height, with an id buffer at fragment output 1
    // for picking: RenderTarget(w, h, true)); called every frame.
    std::function<void(const RenderTarget&, const LiveInput&)> draw;
    // The lab's ImGui widgets (ImGui::SliderFloat...), inside the overlay; optional.
    std::function<void()> controls;
    // Lines of text for the overlay under the widgets ("picked: arm 2"); optional.
    std::function<std::string()> status;
};

// Opens a width x height window (scaled down to fit 1024 pixels) with a GL 3.3 core context,
// calls setup() with that context current (the lab makes its programs and meshes there, and
// they are destroyed with the returned LiveLab, before the context), then draws frames until
// the window is closed (Esc, q, or the close button). The overlay shows the time per frame.
// If setup or a frame throws, the window closes and the exception is rethrown here.
// No display: throws cg::InputError with one line, before setup is called.
// The viewer's environment variables apply (cg/viewer.h): CG_VIEWER_CLOSE_AFTER_FRAMES=N,
// CG_VIEWER_SCREENSHOT=file.png, CG_VIEWER_HIDE_OVERLAY=1 (the frame is then the picture).
void runLiveWindow(const std::string& title, int width, int height,
                   const std::function<LiveLab()>& setup);

// Copies a picture (linear RGB, row 0 at the top, the target's size or not: it is stretched)
// into a render target, for a lab that draws its frames on the CPU (cg/mesh.h's renderMesh, a
// canvas) rather than with GL.
void showImage(const Image& picture, const RenderTarget& target);

} // namespace cg::gl
