// Lab 23-subdivision: OpenSubdiv's side of support.h (OsdRefinement), and no tests. The one
// file that includes OpenSubdiv's headers, which are heavy, so each test file compiles quickly.
// Catmull-Clark with boundary edges and corners sharp (VTX_BOUNDARY_EDGE_AND_CORNER) and creases
// of infinite sharpness, positions refined and limited in double.
#include "support.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <stdexcept>

namespace sdtest {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

struct OsdVertex {
    double p[3] = {0, 0, 0};
    void Clear() { p[0] = p[1] = p[2] = 0; }
    void AddWithWeight(const OsdVertex& s, double w) {
        p[0] += w * s.p[0];
        p[1] += w * s.p[1];
        p[2] += w * s.p[2];
    }
};

std::vector<Point> points(const std::vector<OsdVertex>& v) {
    std::vector<Point> out;
    for (const OsdVertex& x : v)
        out.emplace_back(x.p[0], x.p[1], x.p[2]);
    return out;
}

} // namespace

struct OsdRefinement::Impl {
    std::unique_ptr<Far::TopologyRefiner> refiner;
    std::vector<std::vector<OsdVertex>> levels; // positions per level, 0 the control mesh
    std::vector<OsdVertex> limit;               // the limit positions of the last level
};

OsdRefinement::OsdRefinement(const ControlMesh& m, int levels) : impl_(std::make_unique<Impl>()) {
    std::vector<int> counts, indices, creasePairs;
    for (const std::vector<int>& face : m.faces) {
        counts.push_back(int(face.size()));
        indices.insert(indices.end(), face.begin(), face.end());
    }
    for (const auto& c : m.creases) {
        creasePairs.push_back(c[0]);
        creasePairs.push_back(c[1]);
    }
    std::vector<float> creaseWeights(m.creases.size(), Sdc::Crease::SHARPNESS_INFINITE);
    Far::TopologyDescriptor desc;
    desc.numVertices = int(m.positions.size());
    desc.numFaces = int(m.faces.size());
    desc.numVertsPerFace = counts.data();
    desc.vertIndicesPerFace = indices.data();
    desc.numCreases = int(m.creases.size());
    desc.creaseVertexIndexPairs = creasePairs.data();
    desc.creaseWeights = creaseWeights.data();
    Sdc::Options sdc;
    sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    Impl& r = *impl_;
    r.refiner.reset(Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
    if (!r.refiner) throw std::runtime_error("OpenSubdiv refused the test's mesh");
    Far::TopologyRefiner::UniformOptions uniform(levels);
    uniform.orderVerticesFromFacesFirst = true;
    uniform.fullTopologyInLastLevel = true;
    if (levels > 0) r.refiner->RefineUniform(uniform);
    r.levels.resize(std::size_t(levels) + 1);
    for (const Point& p : m.positions)
        r.levels[0].push_back({{p.x, p.y, p.z}});
    Far::PrimvarRefinerReal<double> primvar(*r.refiner);
    for (int k = 1; k <= levels; ++k) {
        r.levels[std::size_t(k)].resize(std::size_t(r.refiner->GetLevel(k).GetNumVertices()));
        OsdVertex* dst = r.levels[std::size_t(k)].data();
        primvar.Interpolate(k, r.levels[std::size_t(k) - 1].data(), dst);
    }
    r.limit.resize(r.levels.back().size());
    OsdVertex* dst = r.limit.data();
    primvar.Limit(r.levels.back().data(), dst);
}

OsdRefinement::~OsdRefinement() = default;

std::vector<Point> OsdRefinement::positions(int level) const {
    return points(impl_->levels[std::size_t(level)]);
}

std::vector<Point> OsdRefinement::limitPoints() const {
    return points(impl_->limit);
}

ControlMesh OsdRefinement::mesh(int level) const {
    const Far::TopologyLevel& l = impl_->refiner->GetLevel(level);
    ControlMesh m;
    m.positions = positions(level);
    for (int f = 0; f < l.GetNumFaces(); ++f) {
        const auto fv = l.GetFaceVertices(f);
        m.faces.emplace_back(fv.begin(), fv.end());
    }
    for (int e = 0; e < l.GetNumEdges(); ++e)
        if (l.GetEdgeSharpness(e) >= Sdc::Crease::SHARPNESS_INFINITE &&
            l.GetEdgeFaces(e).size() == 2)
            m.creases.push_back({l.GetEdgeVertices(e)[0], l.GetEdgeVertices(e)[1]});
    return m;
}

int OsdRefinement::faceCount(int level) const {
    return impl_->refiner->GetLevel(level).GetNumFaces();
}

int OsdRefinement::edgeCount(int level) const {
    return impl_->refiner->GetLevel(level).GetNumEdges();
}

int OsdRefinement::findEdge(int level, int a, int b) const {
    return impl_->refiner->GetLevel(level).FindEdge(a, b);
}

} // namespace sdtest
