// Lab 27 image tests: one sphere of each model under the gallery's sun and sky, rendered with
// the model's own importance sampling, against a converged reference by a z-test of the mean
// over the image and its 8 x 8 tiles (never pixel by pixel: the picture is noisy).
#include "gallery.h"
#include "support.h"

using namespace brdf;
using namespace brdftest;

namespace {

cg::testing::StatisticalCheck sphereCheck() {
    cg::testing::StatisticalCheck c;
    c.spp = 16;
    c.referenceSpp = 4096;
    c.seed = 1; // moved by seeded() below
    c.tileSize = 8;
    c.zBound = 5.0;
    return c;
}

void expectSphere(Model model, const std::string& name, const std::string& hint) {
    const Material m{model, 0.8, 0.3, 0.9};
    cg::testing::expectConvergesTo(
        name, [&](int spp, uint64_t seed) { return renderGallery({m}, 24, 24, spp, seeded(seed)); },
        sphereCheck(),
        hint + " Open z.png: red tiles are too bright, blue too dark; the unit tests of the same "
               "task say which function is off.");
}

TEST(Images, Task1_LambertianSphere) {
    expectSphere(Model::Lambertian, "lambertian",
                 "A Lambertian sphere lit by its cosine-weighted samples: too bright by pi "
                 "without the 1/pi, dark at the rim if the cosine density is wrong (§27.5.2).");
}
TEST(Images, Task2_PhongSphere) {
    expectSphere(Model::Phong, "phong",
                 "The Phong sphere: its highlight comes from samplePhong weighted by phongPdf "
                 "(§27.5.3, §27.5.5).");
}
TEST(Images, Task2_BlinnPhongSphere) {
    expectSphere(Model::BlinnPhong, "blinn-phong",
                 "The Blinn-Phong sphere: the half vector's density needs 1 / (4 wo . h) "
                 "(§27.5.3, §27.5.5).");
}
TEST(Images, Task3_CookTorranceSphere) {
    expectSphere(Model::CookTorrance, "cook-torrance",
                 "The Cook-Torrance sphere: D, G, F and the GGX density (§27.8.3).");
}
TEST(Images, Task4_OrenNayarSphere) {
    expectSphere(Model::OrenNayar, "oren-nayar",
                 "The Oren-Nayar sphere: flatter than Lambert's, brighter at the rim towards the "
                 "light (§27.8.4).");
}

} // namespace
