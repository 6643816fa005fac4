// Lab 37-bvh (given): each structure behind RayQuery, calling your build and trace functions.
#include "query.h"

namespace accel {

std::string structureName(Structure s) {
    switch (s) {
    case Structure::List:
        return "list";
    case Structure::Grid:
        return "grid";
    case Structure::Bvh:
        return "bvh";
    case Structure::KdTree:
        return "kd-tree";
    }
    return "?";
}

namespace {

class ListQuery : public RayQuery {
public:
    explicit ListQuery(const Triangles& t) : triangles_(t) {}
    std::optional<Hit> closestHit(const Ray& ray, TraceStats& stats) const override {
        return traceList(triangles_, ray, Query::Closest, stats);
    }
    bool anyHit(const Ray& ray, TraceStats& stats) const override {
        return traceList(triangles_, ray, Query::Any, stats).has_value();
    }
    std::size_t nodes() const override { return 1; }
    std::size_t references() const override { return triangles_.size(); }

private:
    Triangles triangles_;
};

class GridQuery : public RayQuery {
public:
    explicit GridQuery(const Triangles& t) : grid_(buildGrid(t)) {}
    std::optional<Hit> closestHit(const Ray& ray, TraceStats& stats) const override {
        return traceGrid(grid_, ray, Query::Closest, stats);
    }
    bool anyHit(const Ray& ray, TraceStats& stats) const override {
        return traceGrid(grid_, ray, Query::Any, stats).has_value();
    }
    std::size_t nodes() const override {
        return std::size_t(grid_.resolution.x) * std::size_t(grid_.resolution.y) *
               std::size_t(grid_.resolution.z);
    }
    std::size_t references() const override { return grid_.cellTriangles.size(); }

private:
    Grid grid_;
};

class BvhQuery : public RayQuery {
public:
    BvhQuery(const Triangles& t, const BuildOptions& o) : bvh_(buildBvh(t, o)) {}
    std::optional<Hit> closestHit(const Ray& ray, TraceStats& stats) const override {
        return traceBvh(bvh_, ray, Query::Closest, stats);
    }
    bool anyHit(const Ray& ray, TraceStats& stats) const override {
        return traceBvh(bvh_, ray, Query::Any, stats).has_value();
    }
    std::size_t nodes() const override { return bvh_.nodes.size(); }
    std::size_t references() const override { return bvh_.triangles.size(); }

private:
    Bvh bvh_;
};

class KdQuery : public RayQuery {
public:
    KdQuery(const Triangles& t, const BuildOptions& o) : tree_(buildKdTree(t, o.maxLeafSize)) {}
    std::optional<Hit> closestHit(const Ray& ray, TraceStats& stats) const override {
        return traceKdTree(tree_, ray, Query::Closest, stats);
    }
    bool anyHit(const Ray& ray, TraceStats& stats) const override {
        return traceKdTree(tree_, ray, Query::Any, stats).has_value();
    }
    std::size_t nodes() const override { return tree_.nodes.size(); }
    std::size_t references() const override { return tree_.leafTriangles.size(); }

private:
    KdTree tree_;
};

} // namespace

std::unique_ptr<RayQuery> makeQuery(Structure s, const Triangles& triangles,
                                    const BuildOptions& options) {
    switch (s) {
    case Structure::List:
        return std::make_unique<ListQuery>(triangles);
    case Structure::Grid:
        return std::make_unique<GridQuery>(triangles);
    case Structure::Bvh:
        return std::make_unique<BvhQuery>(triangles, options);
    case Structure::KdTree:
        return std::make_unique<KdQuery>(triangles, options);
    }
    return nullptr;
}

} // namespace accel
