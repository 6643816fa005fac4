// Lab 29-light-transport: your file. Book chapter 29, "Light Transport" (§29.2-29.8).
//
// Tasks, in order (handouts/29-light-transport.md has the details, the pictures and the
// extremes):
//   29.1 transportKernel                    the kernel of the rendering equation's area form
//   29.2 exactRadiance, exactPartialSum     the sphere's rendering equation solved by hand
//   29.3 zoneEmission, transportMatrix,     the series of bounces, summed on a discretized
//        neumannSeries                      transport operator
//   29.4 scatter, tracePath, pathRadiance   Monte Carlo path tracing, with Russian roulette
//   29.5 heckbertString, compileHeckbert,   Heckbert's classes of light paths, and the light
//        radianceOfClass                    each class carries
//
// Each CG_TODO throws "not implemented" until you replace it with your code.
#include "light_transport.h"

#include "cg/error.h"
#include <algorithm>
#include <cmath>
#include <memory>

namespace lt {

// Task 29.1 (§29.2.1, §29.4): (rho / pi) cos(theta_x) cos(theta_y) / r^2, each cosine clamped
// at 0. The direction from x to y is (y - x) / r; from y back to x it is the opposite.
double transportKernel(const glm::dvec3& x, const glm::dvec3& nx, const glm::dvec3& y,
                       const glm::dvec3& ny, double albedo) {
    const glm::dvec3 d = y - x;
    const double r2 = glm::dot(d, d);
    const double r = std::sqrt(r2);
    const double cosX = std::max(0.0, glm::dot(nx, d) / r);
    const double cosY = std::max(0.0, -glm::dot(ny, d) / r);
    return albedo / kPi * cosX * cosY / r2;
}

// Task 29.2 (§29.6): write A for the mean of L over the wall and average
// L(y) = Le(y) + rho A over the wall: A = mean(Le) + rho A. Solve for A.
double exactRadiance(const SphereScene& s, const glm::dvec3& y) {
    const double rho = s.albedo();
    const double meanEmission = s.emittedRadiance * capFraction(s);
    return emitted(s, y) + rho * meanEmission / (1.0 - rho);
}

// Task 29.2 (§29.6, §29.7): bounce k >= 1 adds rho^k times the mean emission everywhere;
// sum the geometric series from k = 1 to `bounces`.
double exactPartialSum(const SphereScene& s, const glm::dvec3& y, int bounces) {
    const double rho = s.albedo();
    const double meanEmission = s.emittedRadiance * capFraction(s);
    // rho + rho^2 + ... + rho^bounces, written so that rho = 1 is no division by 0
    double series = 0.0, power = 1.0;
    for (int k = 1; k <= bounces; ++k) {
        power *= rho;
        series += power;
    }
    return emitted(s, y) + meanEmission * series;
}

// Task 29.3 (§29.7): zone i is [z0, z1] = [-R + 2R i / n, ...]; the cap is [capZ R, R].
std::vector<double> zoneEmission(const SphereScene& s, int zones) {
    std::vector<double> Le(size_t(zones), 0.0);
    const double R = s.radiusM, cap = std::clamp(s.capZ, -1.0, 1.0) * R;
    for (int i = 0; i < zones; ++i) {
        const double z0 = -R + 2.0 * R * i / zones, z1 = -R + 2.0 * R * (i + 1) / zones;
        const double inside = std::max(0.0, z1 - std::max(z0, cap));
        Le[size_t(i)] = s.emittedRadiance * inside / (z1 - z0);
    }
    return Le;
}

// Task 29.3 (§29.4, §29.7): each zone has the area 4 pi R^2 / n; the points are on the circle
// of radius sqrt(R^2 - z^2) at the zone's middle z.
std::vector<double> transportMatrix(const SphereScene& s, int zones) {
    const double R = s.radiusM;
    const double area = 4.0 * kPi * R * R / zones;
    const auto point = [&](int i, double azimuth) {
        const double z = -R + 2.0 * R * (i + 0.5) / zones;
        const double ring = std::sqrt(std::max(0.0, R * R - z * z));
        return glm::dvec3(ring * std::cos(azimuth), ring * std::sin(azimuth), z);
    };
    std::vector<double> T(size_t(zones) * size_t(zones));
    for (int i = 0; i < zones; ++i)
        for (int j = 0; j < zones; ++j) {
            const glm::dvec3 x = point(i, 0.0), y = point(j, kPi);
            T[size_t(i) * zones + j] =
                transportKernel(x, inwardNormal(x), y, inwardNormal(y), s.diffuseAlbedo) * area;
        }
    return T;
}

// Task 29.3 (§29.7): S_0 = Le; S_k = Le + T S_(k-1).
std::vector<std::vector<double>> neumannSeries(const std::vector<double>& T,
                                               const std::vector<double>& Le, int bounces) {
    const size_t n = Le.size();
    std::vector<std::vector<double>> sums;
    sums.reserve(size_t(bounces) + 1);
    sums.push_back(Le);
    for (int k = 1; k <= bounces; ++k) {
        const std::vector<double>& previous = sums.back();
        std::vector<double> next(Le);
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j)
                next[i] += T[i * n + j] * previous[j];
        sums.push_back(std::move(next));
    }
    return sums;
}

// Task 29.4 (§29.5, §29.7): pick the event from u.x, then the direction and the weight.
// The mirror direction of d about n is d - 2 (d . n) n.
Bounce scatter(const SphereScene& s, const glm::dvec3& y, const glm::dvec3& incoming,
               const glm::dvec3& u, bool roulette) {
    const double rhoD = s.diffuseAlbedo, rhoS = s.specularAlbedo, rho = rhoD + rhoS;
    Bounce b;
    if (rho <= 0.0) return b;
    double pD, pS;
    if (roulette) {
        pD = rhoD, pS = rhoS;
        b.event = u.x < rhoD ? 'D' : u.x < rho ? 'S' : 'A';
    } else {
        pS = rhoS / rho, pD = 1.0 - pS;
        b.event = u.x < pS ? 'S' : 'D';
    }
    const glm::dvec3 n = inwardNormal(y);
    if (b.event == 'D') {
        b.direction = cosineDirection(n, u.y, u.z);
        const double cosine = glm::dot(n, b.direction);
        b.weight = (rhoD / kPi) * cosine / (cosineDensity(n, b.direction) * pD);
    } else if (b.event == 'S') {
        b.direction = incoming - 2.0 * glm::dot(incoming, n) * n;
        b.weight = rhoS / pS;
    }
    return b;
}

// Task 29.4 (§29.7): hit, record, scatter, until the path ends.
void tracePath(const SphereScene& s, const glm::dvec3& eye, const glm::dvec3& direction,
               cg::Rng& rng, const TraceOptions& options, Path& path) {
    path.eye = eye;
    path.vertices.clear();
    glm::dvec3 origin = eye, d = direction;
    double throughput = 1.0;
    for (int bounces = 0;; ++bounces) {
        PathVertex v;
        v.point = wallHit(s, origin, d);
        v.emitted = emitted(s, v.point);
        v.throughput = throughput;
        path.vertices.push_back(v);
        if (options.maxBounces >= 0 && bounces >= options.maxBounces) break;
        glm::dvec3 u;
        u.x = rng.uniformDouble();
        u.y = rng.uniformDouble();
        u.z = rng.uniformDouble();
        const Bounce b = scatter(s, v.point, d, u, options.roulette);
        if (b.event == 'A' || b.weight == 0.0) break;
        path.vertices.back().event = b.event;
        throughput *= b.weight;
        origin = v.point;
        d = b.direction;
    }
}

// Task 29.4 (§29.7): the sum of throughput * emitted.
double pathRadiance(const Path& path) {
    double L = 0.0;
    for (const PathVertex& v : path.vertices)
        L += v.throughput * v.emitted;
    return L;
}

// Task 29.5 (§29.8): 'L', the events of vertices k - 1 down to 0, 'E'.
std::string heckbertString(const Path& path, size_t k) {
    std::string s = "L";
    for (size_t i = k; i-- > 0;)
        s += path.vertices[i].event;
    s += 'E';
    return s;
}

// Task 29.5 (§29.8): parse once, into a graph the matcher then runs over each string.
HeckbertMatcher compileHeckbert(const std::string& pattern) {
    // A Thompson construction. The pattern becomes a graph of states: a letter state moves on to
    // `next` when the string's character is its letter; a split state (an operator's branches)
    // moves to both of its targets at once, reading nothing. The string matches when the states
    // reached after its last character include the end, state 0.
    struct State {
        char letter = 0; // 0: a split (or the end, when both targets are -1)
        int next = -1, other = -1;
    };
    // A piece of graph: its start state and the dangling exits to patch to what follows.
    struct Fragment {
        int start;
        std::vector<std::pair<int, bool>> exits; // (state, its `other` target?)
    };
    struct Compiler {
        const std::string& p;
        size_t at = 0;
        std::vector<State> states{State{}}; // the end

        [[noreturn]] void fail(char c, size_t where, const std::string& why) const {
            throw cg::InputError("pattern '" + p + "': '" + std::string(1, c) + "' at character " +
                                 std::to_string(where + 1) + " " + why);
        }
        int add(State s) {
            states.push_back(s);
            return int(states.size()) - 1;
        }
        void patch(const Fragment& f, int target) {
            for (auto [state, other] : f.exits)
                (other ? states[size_t(state)].other : states[size_t(state)].next) = target;
        }
        Fragment alternation() {
            Fragment left = concatenation();
            while (at < p.size() && p[at] == '|') {
                ++at;
                const Fragment right = concatenation();
                left.start = add(State{0, left.start, right.start});
                left.exits.insert(left.exits.end(), right.exits.begin(), right.exits.end());
            }
            return left;
        }
        Fragment concatenation() {
            if (at == p.size() || p[at] == '|' || p[at] == ')') { // empty: a split that goes on
                const int s = add(State{});
                return {s, {{s, false}}};
            }
            Fragment whole = repetition();
            while (at < p.size() && p[at] != '|' && p[at] != ')') {
                const Fragment part = repetition();
                patch(whole, part.start);
                whole.exits = part.exits;
            }
            return whole;
        }
        Fragment repetition() {
            Fragment f = atom();
            while (at < p.size() && (p[at] == '*' || p[at] == '+' || p[at] == '?')) {
                const char op = p[at++];
                const int split = add(State{0, f.start, -1});
                if (op == '*') { // the split tries the body or leaves; the body comes back
                    patch(f, split);
                    f = {split, {{split, true}}};
                } else if (op == '+') { // the body once, then the split
                    patch(f, split);
                    f = {f.start, {{split, true}}};
                } else { // '?': the body or nothing
                    f.exits.push_back({split, true});
                    f.start = split;
                }
            }
            return f;
        }
        Fragment atom() {
            const size_t where = at;
            const char c = p[at++];
            if (c == 'L' || c == 'D' || c == 'S' || c == 'E') {
                const int s = add(State{c, -1, -1});
                return {s, {{s, false}}};
            }
            if (c == '(') {
                const Fragment inner = alternation();
                if (at >= p.size() || p[at] != ')') fail('(', where, "is never closed");
                ++at;
                return inner;
            }
            if (c == '*' || c == '+' || c == '?') fail(c, where, "repeats nothing");
            fail(c, where, "is not one of L, D, S, E, |, *, +, ?, (, )");
        }
    };
    Compiler compiler{pattern};
    const Fragment f = compiler.alternation();
    if (compiler.at < pattern.size()) // only a ')' stops the top level early
        compiler.fail(')', compiler.at, "closes nothing");
    compiler.patch(f, 0);
    auto graph = std::make_shared<const std::vector<State>>(std::move(compiler.states));
    const int start = f.start;
    return [graph, start](const std::string& lightPath) {
        const std::vector<State>& g = *graph;
        std::vector<int> current, next, stack;
        std::vector<char> seen(g.size(), 0);
        // Adds s and every state its splits reach without reading to `set`.
        const auto reach = [&](int s, std::vector<int>& set) {
            stack.assign(1, s);
            while (!stack.empty()) {
                const int t = stack.back();
                stack.pop_back();
                if (t < 0 || seen[size_t(t)]) continue;
                seen[size_t(t)] = 1;
                set.push_back(t);
                if (g[size_t(t)].letter == 0) {
                    stack.push_back(g[size_t(t)].other);
                    stack.push_back(g[size_t(t)].next);
                }
            }
        };
        reach(start, current);
        for (const char c : lightPath) {
            next.clear();
            std::fill(seen.begin(), seen.end(), 0);
            for (const int s : current)
                if (g[size_t(s)].letter == c) reach(g[size_t(s)].next, next);
            current.swap(next);
            if (current.empty()) return false;
        }
        return std::find(current.begin(), current.end(), 0) != current.end();
    };
}

// Task 29.5 (§29.8): the terms of pathRadiance whose strings match.
double radianceOfClass(const Path& path, const HeckbertMatcher& matches) {
    double L = 0.0;
    for (size_t k = 0; k < path.vertices.size(); ++k) {
        const PathVertex& v = path.vertices[k];
        if (v.emitted != 0.0 && matches(heckbertString(path, k))) L += v.throughput * v.emitted;
    }
    return L;
}

} // namespace lt
