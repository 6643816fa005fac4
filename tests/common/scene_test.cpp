// Scene files: what is read, and every problem reported at its line.
#include "cg/error.h"
#include "cg/scene.h"

#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

class SceneFile : public ::testing::Test {
protected:
    fs::path dir = fs::temp_directory_path() /
                   ("cg_scene_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
    void SetUp() override {
        fs::remove_all(dir);
        fs::create_directories(dir);
        write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    }
    // The message of the InputError that loading `text` throws ("" if none).
    std::string error(const std::string& text, cg::SceneFeatures f = {}) {
        const std::string path = write("scene.json", text);
        try {
            cg::loadScene(path, f);
        } catch (const cg::InputError& e) {
            const std::string m = e.what();
            return m.substr(0, path.size()) == path ? "scene.json" + m.substr(path.size()) : m;
        }
        return "";
    }
};

const char* kGood = R"({
  // comments are allowed
  "camera": {"position": [0, 0, 5], "target": [0, 0, 0], "fov": 40},
  "materials": {"red": {"diffuse": [0.7, 0.1, 0.1], "glossy": [0.2, 0.2, 0.2], "shininess": 50}},
  "meshes": [{"obj": "tri.obj", "material": "red", "translate": [1, 0, 0], "scale": 2}],
  "lights": [{"position": [0, 4, 4], "power": [100, 100, 100]}]
})";

TEST_F(SceneFile, ReadsEverything) {
    const cg::Scene s = cg::loadScene(write("scene.json", kGood));
    EXPECT_DOUBLE_EQ(s.camera.verticalFovDegrees, 40);
    ASSERT_EQ(s.triangles.size(), 1u);
    EXPECT_EQ(s.triangles[0].p[1], glm::dvec3(3, 0, 0)); // scaled by 2, then moved by 1
    EXPECT_EQ(s.triangles[0].n[0], glm::dvec3(0, 0, 1));
    EXPECT_EQ(s.materials[size_t(s.triangles[0].material)].name, "red");
    EXPECT_FLOAT_EQ(s.materials[size_t(s.triangles[0].material)].shininess, 50);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_FLOAT_EQ(s.lights[0].powerWatts.g, 100);
}

TEST_F(SceneFile, UnknownKeyIsNamedWithItsLine) {
    EXPECT_EQ(error("{\n \"camera\": {\"position\": [0,0,5], \"target\": [0,0,0]},\n"
                    " \"meshes\": [{\"obj\": \"tri.obj\",\n   \"colour\": [1,0,0]}]\n}")
                  .substr(0, 38),
              "scene.json:4: unknown key \"colour\" in ");
}

TEST_F(SceneFile, FeaturesALabDoesNotTeachAreErrors) {
    cg::SceneFeatures lambertOnly;
    lambertOnly.glossy = false;
    std::string e = error(kGood, lambertOnly);
    EXPECT_EQ(e.substr(0, 34), "scene.json:4: unknown key \"glossy\"") << e;
    cg::SceneFeatures noLights;
    noLights.pointLights = false;
    e = error(kGood, noLights);
    EXPECT_EQ(e.substr(0, 34), "scene.json:6: unknown key \"lights\"") << e;
    EXPECT_EQ(error("{\"camera\": {\"type\": \"orthographic\", \"position\": [0,0,5],"
                    " \"target\": [0,0,0]},\n\"meshes\": [{\"obj\": \"tri.obj\"}]}")
                  .substr(0, 40),
              "scene.json:1: camera type \"orthographic\"");
}

TEST_F(SceneFile, SyntaxErrorNamesItsLine) {
    const std::string e = error("{\n\"camera\": {\"position\": [0,0,5],\n\"target\": [0,0,0]\n"
                                "\"meshes\": []}");
    EXPECT_EQ(e.substr(0, 19), "scene.json:4: JSON ") << e;
}

TEST_F(SceneFile, RangesAndTypesAreChecked) {
    const std::string head = "{\"camera\": {\"position\": [0,0,5], \"target\": [0,0,0]},\n";
    EXPECT_EQ(error(head + "\"meshes\": [{\"obj\": \"tri.obj\", \"material\": \"none\"}]}")
                  .substr(0, 41),
              "scene.json:2: no material named \"none\" in");
    EXPECT_EQ(error(head + "\"materials\": {\"m\": {\"diffuse\": [0.5, 2, 0]}},\n"
                           "\"meshes\": [{\"obj\": \"tri.obj\"}]}")
                  .substr(0, 26),
              "scene.json:2: the value 2 ");
    EXPECT_EQ(error(head + "\"meshes\": [{\"obj\": \"tri.obj\"}],\n\"lights\": [{\"position\":"
                           " [0,1,0], \"power\": \"lots\"}]}")
                  .substr(0, 39),
              "scene.json:3: expected 3 numbers [x, y,");
    EXPECT_EQ(error("{\"camera\": {\"position\": [0,0,5], \"target\": [0,0,0], \"up\": [0,0,1]},"
                    "\n\"meshes\": [{\"obj\": \"tri.obj\"}]}")
                  .substr(0, 29),
              "scene.json:1: the camera: up ");
}

TEST_F(SceneFile, MissingAndMalformedMeshes) {
    const std::string head = "{\"camera\": {\"position\": [0,0,5], \"target\": [0,0,0]},\n";
    std::string e = error(head + "\"meshes\": [\n{\"obj\": \"nowhere.obj\"}]}");
    EXPECT_EQ(e.substr(0, 14), "scene.json:3: ") << e;
    EXPECT_NE(e.find("nowhere.obj: no such mesh file"), std::string::npos) << e;
    write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n");
    e = error(head + "\"meshes\": [{\"obj\": \"nan.obj\"}]}");
    EXPECT_NE(e.find("nan.obj:3: 'nan' is not a finite number"), std::string::npos) << e;
    write("empty.obj", "v 0 0 0\n");
    e = error(head + "\"meshes\": [{\"obj\": \"empty.obj\"}]}");
    EXPECT_NE(e.find("empty.obj: no faces"), std::string::npos) << e;
    write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    e = error(head + "\"meshes\": [{\"obj\": \"bad.obj\"}]}");
    EXPECT_NE(e.find("bad.obj: "), std::string::npos) << e;
    EXPECT_EQ(error("").substr(0, 19), "scene.json:1: JSON ");
}

// Found by fuzzing (tests/fuzz/): a number too large for a double is the JSON reader's
// out_of_range, not a parse_error, and escaped as an uncaught exception.
TEST_F(SceneFile, NumberTooLargeNamesItsLine) {
    const std::string e = error("{\"camera\": {\"position\": [0,0,5],\n\"target\": [0,0,1e999]},"
                                "\n\"meshes\": [{\"obj\": \"tri.obj\"}]}");
    EXPECT_EQ(e, "scene.json:2: JSON number overflow parsing '1e999'") << e;
}

// Found by fuzzing: tinyobjloader reads its extensions "vw" (skin weights) and "t" (tags)
// without checks (a joint id of 2e21 into an int). The kit's OBJ subset has neither; its lines
// end where tinyobjloader's do (a lone '\r' too); a material library is never read.
TEST_F(SceneFile, ObjStatementsOutsideTheKitsSubsetAreErrors) {
    const std::string head = "{\"camera\": {\"position\": [0,0,5], \"target\": [0,0,0]},\n";
    write("vw.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvw 0 2e21 1\nf 1 2 3\n");
    std::string e = error(head + "\"meshes\": [{\"obj\": \"vw.obj\"}]}");
    EXPECT_NE(e.find("vw.obj:4: 'vw' is not an OBJ statement this kit reads"), std::string::npos)
        << e;
    write("cr.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n# a comment\rvw 0 2e21 1\nf 1 2 3\n");
    e = error(head + "\"meshes\": [{\"obj\": \"cr.obj\"}]}");
    EXPECT_NE(e.find("cr.obj:5: 'vw' is not an OBJ statement"), std::string::npos) << e;
    write("mtl.obj", "mtllib absent.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
    EXPECT_EQ(error(head + "\"meshes\": [{\"obj\": \"mtl.obj\"}]}"), "");
    write("big.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 1000000000\n");
    e = error(head + "\"meshes\": [{\"obj\": \"big.obj\"}]}");
    EXPECT_NE(e.find("big.obj: "), std::string::npos) << e;
}

// Found with fuzz.scene's one-line check: a key or an OBJ path with an escaped line break
// ("a\nb") made the error two lines; such characters are shown escaped, as in the JSON.
TEST_F(SceneFile, ErrorsStayOnOneLine) {
    const std::string head = "{\"camera\": {\"position\": [0,0,5], \"target\": [0,0,0]},\n";
    std::string e = error(head + "\"meshes\": [{\"obj\": \"tri.obj\"}], \"x\\ny\": 1}");
    EXPECT_NE(e.find(": unknown key \"x\\ny\" in the scene"), std::string::npos) << e;
    e = error(head + "\"meshes\": [{\"obj\": \"a\\r\\nb.obj\"}]}");
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    EXPECT_NE(e.find("a\\r\\nb.obj: no such mesh file"), std::string::npos) << e;
}

// Found by fuzzing: the face normal of a triangle at 1e308 (its edges overflow) and the normals
// under a scale of 1e300 (its determinant overflows) were NaN; they are unit.
TEST_F(SceneFile, NormalsStayUnitAtTheEdgesOfTheRange) {
    const std::string obj = write("far.obj", "v 1e308 0 0\nv -1e308 0 0\nv 0 1e308 0\nf 1 2 3\n"
                                             "vn 1e308 1e308 0\nf 1//1 2//1 3//1\n");
    for (const cg::Triangle& t : cg::loadObj(obj))
        for (const glm::dvec3& n : t.n)
            EXPECT_NEAR(glm::length(n), 1.0, 1e-12) << n.x << " " << n.y << " " << n.z;
    const std::string path = write("scene.json", "{\"camera\": {\"position\": [0,0,5], "
                                                 "\"target\": [0,0,0]}, \"meshes\": [{\"obj\": "
                                                 "\"tri.obj\", \"scale\": 1e300}]}");
    for (const cg::Triangle& t : cg::loadScene(path).triangles)
        for (const glm::dvec3& n : t.n)
            EXPECT_NEAR(glm::length(n), 1.0, 1e-12) << n.x << " " << n.y << " " << n.z;
}

// Found by fuzzing: "0e803" is 0 to strtod but nan to tinyobjloader, whose values are what
// the kit uses: they are checked too.
TEST_F(SceneFile, NumbersTinyobjloaderReadsAsNotFiniteAreErrors) {
    const std::string obj = write("e.obj", "v 0 0 0\nv 1 0 0\nv 0e803 1 0\nf 1 2 3\n");
    try {
        cg::loadObj(obj);
        FAIL() << "no error";
    } catch (const cg::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("e.obj:3: tinyobjloader reads a number of this "
                                             "vertex as nan"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(SceneFile, MissingSceneFile) {
    try {
        cg::loadScene((dir / "absent.json").string());
        FAIL() << "no error";
    } catch (const cg::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("absent.json: cannot open"), std::string::npos);
    }
}

} // namespace
