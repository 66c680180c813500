#pragma once
// Coloured noise with power spectrum ~ 1/f^alpha, made by filtering white Gaussian noise with
// Kasdin's truncated IIR filter (N. J. Kasdin, "Discrete simulation of colored noise and
// stochastic processes and 1/f^alpha power law noise generation", Proc. IEEE 83(5), 1995;
// OpenRocket techdoc 4.1.2, eqs. 4.5-4.6):
//     x_n = w_n - a_1 x_{n-1} - ... - a_P x_{n-P},   a_0 = 1,  a_k = (k - 1 - alpha/2) a_{k-1} / k.
// With P poles the spectrum follows 1/f^alpha above a limiting frequency and is flat below it,
// so the variance is finite. The output is divided by the filter's stationary standard deviation
// (sqrt of the sum of the squared impulse response), so it has zero mean and unit variance.
//
// Deterministic: the white noise comes from std::mt19937_64 with the given seed, turned into
// Gaussian deviates by the Marsaglia polar method written here (std::normal_distribution is
// implementation-defined and would differ between standard libraries). The sequence starts
// stationary: the filter's P past outputs are drawn from their stationary distribution, the
// zero-mean Gaussian whose covariance is the Toeplitz matrix of the autocovariances
// gamma_0 .. gamma_{P-1} (gamma_k = sum_n h_n h_{n+k}, h the impulse response), as P Gaussian
// deviates times its Cholesky factor. That is exact for a linear filter driven by Gaussian noise
// (Brockwell & Davis, Time Series: Theory and Methods, 2nd ed., Sect. 3.3 and 5.1), where a
// run-in only approaches it; until issue 16's third round a run-in of 4096 samples was used, so a
// seed gives another (equally distributed) realisation than it did before.
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace loft {

class PinkNoise {
public:
    // alpha in (0, 2); poles 1..64. Invalid values are clamped into range (this class is
    // internal; WindModel validates user input).
    PinkNoise(double alpha, int poles, uint64_t seed);

    double next();                           // one unit-variance sample
    const std::vector<double>& coefficients() const { return a_; } // a_1..a_P
    double rawStandardDeviation() const { return rawSigma_; }

    // Standard deviation of the unnormalised filter output for unit white noise.
    static double stationaryStandardDeviation(const std::vector<double>& a);
    // Autocovariances gamma_0 .. gamma_{P-1} of the unnormalised output for unit white noise
    // (gamma_0 is the square of stationaryStandardDeviation).
    static std::vector<double> autocovariances(const std::vector<double>& a);

private:
    double gaussian();
    // The impulse response of the filter, until its tail no longer matters at double precision.
    static std::vector<double> impulseResponse(const std::vector<double>& a);
    // What the start of a filter needs whatever its seed: the standard deviation of its raw
    // output and the Cholesky factor of the covariance of its P past outputs. The same for
    // every filter of one (alpha, poles) after clamping, so computed once per process and
    // shared, under a lock (a Monte Carlo makes one filter a run on each thread; the impulse
    // response behind it was about 5 % of a run's draw, docs/performance.md).
    struct StationaryStart {
        double rawSigma = 1;
        std::vector<double> cholesky;  // row-major lower triangle, P x P
    };
    static std::shared_ptr<const StationaryStart> stationaryStartFor(double alpha, int poles,
                                                                     const std::vector<double>& a);
    // Draws history_ from the stationary distribution of the filter's past outputs.
    void startStationary(const StationaryStart& start);

    std::mt19937_64 rng_;
    std::vector<double> a_;        // a_1 .. a_P
    std::vector<double> history_;  // x_{n-1} .. x_{n-P}, newest first
    double rawSigma_ = 1;
    bool hasSpare_ = false;
    double spare_ = 0;
};

} // namespace loft
