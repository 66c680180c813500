#include "atmosphere/PinkNoise.h"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace loft {

std::vector<double> PinkNoise::impulseResponse(const std::vector<double>& a)
{
    // h of 1 / (1 + a_1 z^-1 + ... + a_P z^-P).
    const size_t p = a.size();
    std::vector<double> h;
    double sum = 0;
    for (size_t n = 0; n < (1u << 20); ++n) {
        double x = n == 0 ? 1.0 : 0.0;
        for (size_t k = 1; k <= p && k <= n; ++k)
            x -= a[k - 1] * h[n - k];
        h.push_back(x);
        sum += x * x;
        // Stop once the tail no longer matters at double precision.
        if (n > 64 && std::abs(x) < 1e-9 * std::sqrt(sum) && std::abs(h[n - 1]) < 1e-9 * std::sqrt(sum))
            break;
    }
    return h;
}

double PinkNoise::stationaryStandardDeviation(const std::vector<double>& a)
{
    // Variance = sum h_n^2.
    double sum = 0;
    for (double x : impulseResponse(a))
        sum += x * x;
    return std::sqrt(sum);
}

std::vector<double> PinkNoise::autocovariances(const std::vector<double>& a)
{
    const std::vector<double> h = impulseResponse(a);
    std::vector<double> gamma(a.size(), 0.0);
    for (size_t k = 0; k < gamma.size(); ++k)
        for (size_t n = 0; n + k < h.size(); ++n)
            gamma[k] += h[n] * h[n + k];
    return gamma;
}

std::shared_ptr<const PinkNoise::StationaryStart> PinkNoise::stationaryStartFor(double alpha, int poles,
                                                                                  const std::vector<double>& a)
{
    struct Entry {
        double alpha;
        int poles;
        std::shared_ptr<const StationaryStart> start;
    };
    static std::mutex mutex;
    static std::vector<Entry> cache;  // a few entries: WindModel uses one (alpha, poles)
    constexpr size_t kMaxCached = 16;
    {
        const std::lock_guard<std::mutex> lock(mutex);
        for (const Entry& e : cache)
            if (e.alpha == alpha && e.poles == poles)
                return e.start;
    }
    // L L^T = C, C_ij = gamma_|i-j| (the covariance of x_{n-1} .. x_{n-P}, the same forward and
    // backward in time).
    const std::vector<double> gamma = autocovariances(a);
    const size_t p = gamma.size();
    auto start = std::make_shared<StationaryStart>();
    start->rawSigma = std::sqrt(gamma[0]);  // = stationaryStandardDeviation(a), the same sum
    std::vector<double>& l = start->cholesky;
    l.assign(p * p, 0.0);
    for (size_t i = 0; i < p; ++i) {
        for (size_t j = 0; j <= i; ++j) {
            double v = gamma[i - j];
            for (size_t k = 0; k < j; ++k)
                v -= l[i * p + k] * l[j * p + k];
            if (i == j)
                l[i * p + i] = std::sqrt(std::max(v, 0.0));  // rounding can leave a tiny negative
            else
                l[i * p + j] = l[j * p + j] > 0 ? v / l[j * p + j] : 0.0;
        }
    }
    const std::lock_guard<std::mutex> lock(mutex);
    if (cache.size() < kMaxCached)
        cache.push_back({alpha, poles, start});
    return start;
}

void PinkNoise::startStationary(const StationaryStart& start)
{
    // history_ = L z, z independent unit Gaussian deviates.
    const size_t p = history_.size();
    const std::vector<double>& l = start.cholesky;
    std::vector<double> z(p);
    for (double& x : z)
        x = gaussian();
    for (size_t i = 0; i < p; ++i) {
        double x = 0;
        for (size_t k = 0; k <= i; ++k)
            x += l[i * p + k] * z[k];
        history_[i] = x;
    }
}

PinkNoise::PinkNoise(double alpha, int poles, uint64_t seed) : rng_(seed)
{
    alpha = std::clamp(alpha, 1e-3, 1.999);
    poles = std::clamp(poles, 1, 64);
    // Kasdin 1995 eq. (116); OpenRocket techdoc eq. 4.6.
    double ak = 1.0;
    for (int k = 1; k <= poles; ++k) {
        ak = (k - 1 - alpha / 2.0) * ak / k;
        a_.push_back(ak);
    }
    history_.assign(a_.size(), 0.0);
    const std::shared_ptr<const StationaryStart> start = stationaryStartFor(alpha, poles, a_);
    rawSigma_ = start->rawSigma;
    startStationary(*start);
}

double PinkNoise::gaussian()
{
    if (hasSpare_) {
        hasSpare_ = false;
        return spare_;
    }
    // Marsaglia polar method on uniform deviates in (-1, 1) built from 53 random bits.
    double u, v, s;
    do {
        u = 2.0 * (static_cast<double>(rng_() >> 11) * 0x1.0p-53) - 1.0;
        v = 2.0 * (static_cast<double>(rng_() >> 11) * 0x1.0p-53) - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double m = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * m;
    hasSpare_ = true;
    return u * m;
}

double PinkNoise::next()
{
    double x = gaussian();
    if (a_.size() == 2) {
        // The wind's two-pole filter (WindModel::kTurbulencePoles) unrolled: the same operations
        // in the same order as the general loop below, so the same numbers (issue 16: a Monte
        // Carlo run draws some 8000 samples).
        x -= a_[0] * history_[0];
        x -= a_[1] * history_[1];
        history_[1] = history_[0];
        history_[0] = x;
        return x / rawSigma_;
    }
    for (size_t k = 0; k < a_.size(); ++k)
        x -= a_[k] * history_[k];
    for (size_t k = history_.size(); k-- > 1;)
        history_[k] = history_[k - 1];
    history_[0] = x;
    return x / rawSigma_;
}

} // namespace loft
