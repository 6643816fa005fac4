// Pearson's chi-square goodness of fit, for the tests of a sampler against the density it claims
// (labs 30 and 27): the statistic, with thin cells pooled, and its p-value from Boost.Math's
// regularized incomplete gamma function. Header-only; link `cg_chisquare` (Boost's headers).
#pragma once
#include <boost/math/special_functions/gamma.hpp>

#include <cmath>
#include <vector>

namespace cg {

struct ChiSquare {
    double statistic = 0;
    int degreesOfFreedom = 0;
    double pValue = 1; // the chance of a statistic this large or larger if the fit were right
};

// Pearson's chi-square of observed against expected counts. Cells whose expected count is under
// `minExpected` are pooled with the ones after them, in order, until the pool's is at least
// that (a thin remainder joins the last pool): the statistic's chi-square distribution is a
// poor approximation for cells expected to hold fewer than about 5.
inline ChiSquare chiSquare(const std::vector<double>& observed,
                           const std::vector<double>& expected, double minExpected = 5) {
    std::vector<double> o, e;
    double po = 0, pe = 0;
    for (size_t i = 0; i < observed.size() && i < expected.size(); ++i) {
        po += observed[i];
        pe += expected[i];
        if (pe >= minExpected) {
            o.push_back(po);
            e.push_back(pe);
            po = pe = 0;
        }
    }
    if (pe > 0 && !e.empty()) {
        o.back() += po;
        e.back() += pe;
    }
    ChiSquare r;
    for (size_t i = 0; i < o.size(); ++i)
        r.statistic += (o[i] - e[i]) * (o[i] - e[i]) / e[i];
    r.degreesOfFreedom = int(o.size()) - 1;
    // P(X >= statistic) for X ~ chi-square(k) is Q(k / 2, statistic / 2).
    r.pValue = r.degreesOfFreedom > 0
                   ? boost::math::gamma_q(r.degreesOfFreedom / 2.0, r.statistic / 2.0)
                   : 1.0;
    return r;
}

// Sidak's correction: the significance each of `tests` independent tests must be held to so
// that all of them together raise a false alarm with probability `familyWise`.
inline double sidakSignificance(int tests, double familyWise = 0.01) {
    return 1.0 - std::pow(1.0 - familyWise, 1.0 / tests);
}

} // namespace cg
