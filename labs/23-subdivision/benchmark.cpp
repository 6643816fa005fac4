// Lab 23 benchmark (not a test): your uniform Catmull-Clark refinement against OpenSubdiv's
// (Far::TopologyRefiner::RefineUniform, then Far::PrimvarRefiner::Interpolate level by level),
// on the tower of data/tower.obj, levels 3 to 6; faces made per second, one thread.
//   tools/labs build lab23_benchmark && build/bin/23-subdivision-benchmark
#include "mesh_file.h"
#include "subdivision.h"

#include <benchmark/benchmark.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <memory>
#include <string>
#include <vector>

using namespace subdiv;
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

const ControlMesh& tower() {
    static const ControlMesh m = readControlMesh(std::string(CG_LAB_DATA_DIR) + "/tower.obj");
    return m;
}

void BM_YourRefinement(benchmark::State& state) {
    const int levels = int(state.range(0));
    std::size_t faces = 0;
    for (auto _ : state) {
        const ControlMesh fine = refineUniform(tower(), levels);
        faces = fine.faces.size();
        benchmark::DoNotOptimize(fine.positions.data());
    }
    state.counters["faces"] = double(faces);
    state.counters["faces/s"] =
        benchmark::Counter(double(faces), benchmark::Counter::kIsIterationInvariantRate);
}

struct Vertex {
    double p[3];
    void Clear() { p[0] = p[1] = p[2] = 0; }
    void AddWithWeight(const Vertex& s, double w) {
        p[0] += w * s.p[0];
        p[1] += w * s.p[1];
        p[2] += w * s.p[2];
    }
};

// OpenSubdiv's topology and positions, both per call: the same work as refineUniform does.
void BM_OpenSubdiv(benchmark::State& state) {
    const int levels = int(state.range(0));
    const ControlMesh& m = tower();
    std::vector<int> counts, indices;
    for (const std::vector<int>& face : m.faces) {
        counts.push_back(int(face.size()));
        indices.insert(indices.end(), face.begin(), face.end());
    }
    Far::TopologyDescriptor desc;
    desc.numVertices = int(m.positions.size());
    desc.numFaces = int(m.faces.size());
    desc.numVertsPerFace = counts.data();
    desc.vertIndicesPerFace = indices.data();
    Sdc::Options sdc;
    sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    std::size_t faces = 0;
    for (auto _ : state) {
        std::unique_ptr<Far::TopologyRefiner> refiner(
            Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
        Far::TopologyRefiner::UniformOptions uniform(levels);
        uniform.fullTopologyInLastLevel = true;
        refiner->RefineUniform(uniform);
        std::vector<Vertex> all(std::size_t(refiner->GetNumVerticesTotal()));
        for (std::size_t v = 0; v < m.positions.size(); ++v)
            all[v] = {{m.positions[v].x, m.positions[v].y, m.positions[v].z}};
        Far::PrimvarRefinerReal<double> primvar(*refiner);
        Vertex* src = all.data();
        for (int k = 1; k <= levels; ++k) {
            Vertex* dst = src + refiner->GetLevel(k - 1).GetNumVertices();
            primvar.Interpolate(k, src, dst);
            src = dst;
        }
        faces = std::size_t(refiner->GetLevel(levels).GetNumFaces());
        benchmark::DoNotOptimize(src);
    }
    state.counters["faces"] = double(faces);
    state.counters["faces/s"] =
        benchmark::Counter(double(faces), benchmark::Counter::kIsIterationInvariantRate);
}

} // namespace

BENCHMARK(BM_YourRefinement)->DenseRange(3, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenSubdiv)->DenseRange(3, 6)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
