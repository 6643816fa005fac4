// Instructor's tool (not a test, not shipped as an answer): lab 15's SOLUTION rasterizes each
// of lab 38's scenes, so that lab 38's tests can hold the binned rasterizer to it, pixel for
// pixel, without carrying a rasterizer of their own. It calls lab 15's rasterizeTriangle
// (built from solutions/15-raycast-raster, target lab15_solution) once per triangle, in order,
// and writes which triangle each pixel shows.
//
//   build/bin/38-lab15-ids OUTDIR SCENE.txt...     writes OUTDIR/<scene's stem>.ids
//   (tests/38-gpu-architecture/lab15/README.md: when to run it, and how the result is checked)
//
// The .ids format: a line "ids WIDTH HEIGHT", then HEIGHT lines of WIDTH numbers, -1 for none.
#include "raycast_raster.h" // lab 15's
#include "scene.h"          // lab 38's

#include <cg/error.h>
#include <cstdio>
#include <filesystem>
#include <fstream>

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s OUTDIR SCENE.txt...\n", argv[0]);
        return 1;
    }
    try {
        for (int a = 2; a < argc; ++a) {
            const gpu::Scene scene = gpu::loadScene(argv[a]);
            lab15::FrameBuffers fb(scene.width, scene.height);
            for (size_t i = 0; i < scene.triangles.size(); ++i) {
                const gpu::ScreenTriangle& t = scene.triangles[i];
                std::array<lab15::ScreenVertex, 3> v;
                for (size_t k = 0; k < 3; ++k) // exactly the fixed-point corners lab 38 reads
                    v[k] = {glm::dvec2(double(t.v[k].x), double(t.v[k].y)) / 256.0, double(t.depth),
                            1.0, glm::dvec3(k == 0, k == 1, k == 2)};
                lab15::rasterizeTriangle(v, int32_t(i), fb);
            }
            const std::filesystem::path out =
                std::filesystem::path(argv[1]) /
                (std::filesystem::path(argv[a]).stem().string() + ".ids");
            std::ofstream f(out);
            f << "ids " << scene.width << " " << scene.height << "\n";
            for (int y = 0; y < scene.height; ++y)
                for (int x = 0; x < scene.width; ++x)
                    f << fb.triangle[size_t(y) * size_t(scene.width) + size_t(x)]
                      << (x + 1 == scene.width ? "\n" : " ");
            if (!f) throw cg::InputError(out.string() + ": cannot write");
            std::printf("wrote %s\n", out.c_str());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
