// cg/mesh_io.h: OBJ and PLY files read as written, and every refusal one line naming file and
// line. (The driver-level cases, one per file a lab reads, are in tests/08-mesh-basics/bad/.)
#include "cg/mesh_io.h"

#include "cg/error.h"
#include "cg/testing.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace {

// A file of its own in the test's scratch folder.
std::string write(const std::string& name, const std::string& text) {
    const std::filesystem::path dir = std::filesystem::path(cg::testing::artifactDir()) / "mesh_io";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
}

void expectRefusal(const std::string& name, const std::string& text, const std::string& words) {
    const std::string path = write(name, text);
    cg::testing::expectRefused([&] { cg::readMeshFile(path); }, name + words, name);
}

const char* kPlyHead = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                       "end_header\n";

} // namespace

TEST(MeshIo, ObjKeepsWhatItIsGiven) {
    // A quad fanned into two triangles (its diagonal not drawn), a spare vertex kept, the same
    // triangle twice kept, UVs and normals per corner, a polyline.
    const std::string path = write("kept.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 9 9 9\n"
                                               "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                                               "f 1/1/1 2/2/1 3/3/1 4/4/1\nf -5/1/1 -4/2/1 -3/3/1\n"
                                               "l 1 5\n");
    const cg::MeshFile f = cg::readMeshFile(path);
    ASSERT_EQ(f.mesh.positions.size(), 5u) << "the spare vertex stays";
    ASSERT_EQ(f.mesh.triangles.size(), 3u);
    EXPECT_EQ(f.mesh.triangles[0], glm::ivec3(0, 1, 2));
    EXPECT_EQ(f.mesh.triangles[1], glm::ivec3(0, 2, 3));
    EXPECT_EQ(f.mesh.triangles[2], glm::ivec3(0, 1, 2)) << "negative indices count back";
    EXPECT_EQ(f.mesh.drawnEdges, (std::vector<std::uint8_t>{3, 6, 7})) << "the diagonal is not drawn";
    EXPECT_EQ(f.faceOfTriangle, (std::vector<int>{0, 0, 1}));
    EXPECT_EQ(f.faceLine, (std::vector<int>{11, 12})) << "the line each face is written on";
    ASSERT_EQ(f.cornerUVs.size(), 9u);
    EXPECT_EQ(f.cornerUVs[4], glm::dvec2(1, 1)) << "triangle 1's corner 1 is the quad's corner 2";
    ASSERT_EQ(f.cornerNormals.size(), 9u);
    EXPECT_EQ(f.cornerNormals[8], glm::dvec3(0, 0, 1));
    ASSERT_EQ(f.polylines.size(), 1u);
    EXPECT_EQ(f.polylines[0], (std::vector<int>{0, 4}));
}

TEST(MeshIo, PlyWithOtherPropertiesAndElements) {
    const std::string path = write(
        "extra.ply", "ply\nformat ascii 1.0\ncomment a quad\nelement vertex 4\nproperty float x\n"
                     "property uchar red\nproperty float y\nproperty float z\nelement face 1\n"
                     "property list uchar int vertex_indices\nproperty int flags\n"
                     "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
                     "0 7 0 0\n1 7 0 0\n1 7 1 0.5\n0 7 1 0\n4 0 1 2 3 9\n0 1\n");
    const cg::TriMesh m = cg::loadMesh(path);
    ASSERT_EQ(m.positions.size(), 4u);
    EXPECT_EQ(m.positions[2], glm::dvec3(1, 1, 0.5)) << "x, y and z found among other properties";
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.triangles[1], glm::ivec3(0, 2, 3));
    EXPECT_EQ(cg::readMeshFile(path).faceLine, std::vector<int>{20}) << "the face's own line";
}

TEST(MeshIo, PlyRoundTrip) {
    cg::TriMesh m;
    m.positions = {{0.1, 0.2, 0.3}, {1.0 / 3.0, 0, 0}, {0, 1e-300, 7}};
    m.triangles = {{0, 1, 2}, {2, 1, 0}};
    const std::string path = write("round.ply", "");
    cg::savePly(m, path);
    const cg::TriMesh back = cg::loadMesh(path);
    EXPECT_EQ(back.positions, m.positions) << "17 digits: doubles come back exactly";
    EXPECT_EQ(back.triangles, m.triangles);
}

TEST(MeshIo, BadFilesNameTheLine) {
    expectRefusal("two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", ":3: a face needs 3 or more vertices, found 2");
    expectRefusal("corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/x 2 3\n", ":4: '1/x' is not a face corner");
    expectRefusal("normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//2 2 3\n", ":4: normal 2 does not exist (0 so far)");
    expectRefusal("statement.obj", "v 0 0 0\nvx 1 0 0\n", ":2: 'vx' is not an OBJ statement read here");
    expectRefusal("inf.obj", "v 0 0 1e999\n", ":1: '1e999' is not a finite number");
    expectRefusal("header.ply", "ply\nformat ascii 1.0\nelement vertex 0\n", ":3: the header has no 'end_header'");
    expectRefusal("xyz.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nend_header\n",
                  ":3: the vertex element needs properties x, y and z");
    expectRefusal("short.ply", std::string(kPlyHead) + "0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n",
                  ":13: the list vertex_indices has 4 entries but the line ends after 3");
    expectRefusal("words.ply", std::string(kPlyHead) + "0 0 0 5\n", ":10: this vertex line has 1 more words");
    expectRefusal("lines.ply", std::string(kPlyHead) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n",
                  ":14: more lines than the header's elements count");
    expectRefusal("type.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty real x\nend_header\n",
                  ":4: expected 'property TYPE NAME'");
    expectRefusal("first.ply", "PLY\n", ":1: a PLY file starts with the line 'ply'");
    expectRefusal("model.stl", "solid\n", ": not a mesh file this kit reads (.obj or .ply)");
}

TEST(MeshIo, MarkedEdgesOfTheWrongLength) {
    cg::TriMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}};
    cg::MeshPicture style;
    style.width = style.height = 8;
    style.markedEdges = {1, 2};
    cg::testing::expectRefused([&] { cg::renderMesh(m, cg::frameMesh(m), style); }, "markedEdges",
                               "two masks for one triangle");
}

TEST(MeshIo, WhatALabNeedsIsRefusedByLine) {
    const cg::MeshNeeds uvs{.textureCoordinates = true};
    const std::string some = write("some-uv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n"
                                                  "f 1/1 2/1 3/1\nf 1/1 2 3/1\n");
    EXPECT_TRUE(cg::readMeshFile(some).cornerUVs.empty()) << "without the need: no UVs, no error";
    cg::testing::expectRefused([&] { cg::readMeshFile(some, uvs); },
                               "some-uv.obj:6: face corner 2 ('2') has no texture coordinate",
                               "a corner without vt");
    const std::string none = write("no-face.obj", "v 0 0 0\nvt 0 0\n");
    cg::testing::expectRefused([&] { cg::readMeshFile(none, uvs); }, "no-face.obj: no faces",
                               "a file without faces");
    const std::string ply = write("uv.ply", std::string(kPlyHead) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    cg::testing::expectRefused([&] { cg::readMeshFile(ply, uvs); },
                               "uv.ply: a PLY file carries no texture coordinates", "PLY");
    EXPECT_EQ(cg::readMeshFile(write("ok.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n"),
                               uvs).cornerUVs.size(), 3u);
}
