// OpenGL for the shader labs (common/README.md, platform notes): a 3.3 core context made headless
// through EGL on Mesa's surfaceless platform (no display, no GPU: llvmpipe draws), an offscreen
// render target read back into an Image, and shader programs whose every GLSL error is one
// line, file:line: message. GL functions come from libepoxy (<epoxy/gl.h>).
// Library cg_gl.
#pragma once
#include "cg/image.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <string>
#include <vector>

namespace cg::gl {

// A GL context, current on the calling thread while it lives. Contexts nest: one made while
// another headless context is current makes that one current again when it is destroyed.
class Context {
public:
    // Headless: EGL, surfaceless Mesa, desktop GL 3.3 core or newer. Throws cg::InputError with
    // one line saying what failed (no EGL, no Mesa platform, no 3.3 context).
    static std::unique_ptr<Context> headless();
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
    std::string renderer() const; // GL_RENDERER, such as "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version() const;  // GL_VERSION, such as "4.5 (Core Profile) Mesa 22.3.6"

private:
    Context() = default;
    struct Egl;
    std::unique_ptr<Egl> egl_;
};

// An offscreen framebuffer: linear RGBA colour in 32-bit floats and a 24-bit depth buffer, and
// with `ids`, a second colour buffer of 32-bit unsigned integers (fragment output 1) for
// picking: an integer per pixel, never blended or filtered.
class RenderTarget {
public:
    // Throws cg::InputError if GL cannot make it.
    RenderTarget(int width, int height, bool ids = false);
    ~RenderTarget();
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;
    void bind() const; // draws land here; the viewport is set to the whole target
    // The colour as RGB, row 0 at the top: GL's rows run bottom-up, and are flipped here, once.
    Image read() const;
    // The id buffer, row 0 at the top (width x height values). Needs `ids`.
    std::vector<unsigned> readIds() const;
    // Clears colour to `rgba`, depth to 1 and the ids (if any) to `id`.
    void clear(const glm::vec4& rgba, unsigned id = 0) const;
    int width() const { return width_; }
    int height() const { return height_; }
    unsigned framebuffer() const { return fbo_; } // the GL name, for copies on the GPU

private:
    int width_, height_;
    unsigned fbo_ = 0, colour_ = 0, depth_ = 0, ids_ = 0;
};

// One of a lab's shader files: its text and the name that messages give it (the file a
// student edits, such as "labs/33-shaders/phong.frag").
struct ShaderFile {
    std::string name;
    std::string source;
};

// The lab's shader files are compiled into each build of the lab (CgLab.cmake embeds the
// starter's, the solution's or a mutant's), so a build always runs the shaders it was built
// with. Throws cg::InputError for a file the lab does not have. It reads a table that the build
// generates for a lab with shader files only: only such a lab's programs may call it.
ShaderFile labShader(const std::string& file);

// A shader file the student has not written yet still holds the marker
//     CG_TODO("Task 33.2: per-fragment Blinn-Phong");
// (which would not compile); this throws cg::NotImplemented naming the file, its line and the
// task, as CG_TODO does in C++. Does nothing for a file without the marker.
void throwIfTodo(const ShaderFile& file);

// A program from a vertex and a fragment shader.
class Program {
public:
    // Throws cg::InputError: "<file>: cannot open the shader file", or the first error of the
    // GLSL compiler's log as "<file>:<line>: <message>", or a link error naming both files.
    static Program fromFiles(const std::string& vertexPath, const std::string& fragmentPath);
    // The lab's files (labShader), each first checked by throwIfTodo.
    static Program fromLab(const std::string& vertexFile, const std::string& fragmentFile);
    // The same from source text; the names stand for the files in messages.
    static Program fromSource(const std::string& vertexSource, const std::string& vertexName,
                              const std::string& fragmentSource, const std::string& fragmentName);
    Program(Program&& other) noexcept;
    Program& operator=(Program&& other) noexcept;
    ~Program();
    void use() const;
    int uniform(const char* name) const; // its location; -1 if the program does not use it
    unsigned id() const { return id_; }

private:
    explicit Program(unsigned id) : id_(id) {}
    unsigned id_ = 0;
};

// "<name>:<line>: <message>" from the first error of a GLSL info log, in the forms of Mesa
// ("0:3(12): error: ..."), NVIDIA ("0(3) : error C0000: ...") and others ("ERROR: 0:3: ...");
// the log's first line when it has none of them.
std::string firstGlslError(const std::string& log, const std::string& name);

// Triangles ready to draw: positions at attribute 0, normals at attribute 1.
class Mesh {
public:
    Mesh(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals);
    ~Mesh();
    Mesh(const Mesh&) = delete;
    Mesh& operator=(const Mesh&) = delete;
    void draw() const; // glDrawArrays(GL_TRIANGLES) over all vertices
    int vertices() const { return count_; }

private:
    unsigned vao_ = 0, buffers_[2] = {0, 0};
    int count_ = 0;
};

} // namespace cg::gl
