// A window that shows a picture the lab makes from its own parameters, and makes it again
// whenever the person changes one of them with the lab's ImGui controls (a radio button for the
// filter, a slider for the footprint...). For pictures that take a moment, not a long render:
// the picture is made on the main thread, between frames (a long render wants cg/viewer.h).
// Library `cg_viewer` (GLFW, Dear ImGui, libepoxy).
#pragma once
#include <functional>
#include <string>

namespace cg {

struct Image;

// The picture of the parameters as they are now: linear RGB or RGBA, the same size every time.
using ExplorerPicture = std::function<Image()>;
// The lab's ImGui widgets, called once a frame inside the overlay: true when a parameter
// changed, so the picture is made again.
using ExplorerControls = std::function<bool()>;

// Makes the picture, then shows it (scaled down to fit 1024 pixels), sRGB-encoded, with the
// overlay (key h hides it): the pixel under the cursor and its value, then the controls. Returns
// when the window is closed (Esc, q, or the close button). A picture of another size than the
// first throws std::invalid_argument; whatever picture or controls throw closes the window and
// is rethrown here.
// No display: throws cg::InputError with one line, once the first picture is made (it gives the
// window its size).
// The viewer's environment variables apply (cg/viewer.h): CG_VIEWER_CLOSE_AFTER_FRAMES=N,
// CG_VIEWER_SCREENSHOT=file.png, and CG_VIEWER_HIDE_OVERLAY=1, with which the last frame is
// exactly the last picture.
void runExplorer(const std::string& title, const ExplorerPicture& picture,
                 const ExplorerControls& controls);

} // namespace cg
