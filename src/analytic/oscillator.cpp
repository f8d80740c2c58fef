#include "analytic/oscillator.hpp"

#include <cmath>
#include <stdexcept>

namespace vde::analytic {

namespace {
using M2 = double[2][2];

void multiply(const M2 a, const M2 b, M2 out) {
    double r[2][2];
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) out[i][j] = r[i][j];
}

// e^A by scaling and squaring with a Taylor series: the scaled matrix has a norm below 1/2, where
// 20 terms are far below double rounding.
void expm(const M2 a, M2 out) {
    double norm = 0.0;
    for (int i = 0; i < 2; ++i) norm = std::fmax(norm, std::fabs(a[i][0]) + std::fabs(a[i][1]));
    int squarings = 0;
    while (norm > 0.5) {
        norm *= 0.5;
        ++squarings;
    }
    const double s = std::ldexp(1.0, -squarings);
    const M2 as = {{a[0][0] * s, a[0][1] * s}, {a[1][0] * s, a[1][1] * s}};
    double sum[2][2] = {{1, 0}, {0, 1}};
    double term[2][2] = {{1, 0}, {0, 1}};
    for (int n = 1; n <= 20; ++n) {
        multiply(term, as, term);
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) {
                term[i][j] /= n;
                sum[i][j] += term[i][j];
            }
    }
    for (int k = 0; k < squarings; ++k) multiply(sum, sum, sum);
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) out[i][j] = sum[i][j];
}
} // namespace

ExactOscillator::ExactOscillator(double m, double k, double c, double h) {
    if (!(m > 0.0 && k > 0.0 && c >= 0.0 && h > 0.0))
        throw std::invalid_argument("ExactOscillator: needs m > 0, k > 0, c >= 0 and h > 0");
    // State (x, v): x' = v, v' = -(k/m) x - (c/m) v + f/m.
    const M2 ah = {{0.0, h}, {-k / m * h, -c / m * h}};
    expm(ah, phi_);
    // Gamma = A^-1 (Phi - I) B with B = (0, 1/m); det A = k/m > 0.
    const double a11 = 0.0, a12 = 1.0, a21 = -k / m, a22 = -c / m;
    const double det = a11 * a22 - a12 * a21;
    const double p0 = phi_[0][1] / m;           // (Phi - I) B, first row
    const double p1 = (phi_[1][1] - 1.0) / m;   // second row
    gamma_[0] = (a22 * p0 - a12 * p1) / det;
    gamma_[1] = (-a21 * p0 + a11 * p1) / det;
}

void ExactOscillator::step(double f) {
    const double x = phi_[0][0] * x_ + phi_[0][1] * v_ + gamma_[0] * f;
    const double v = phi_[1][0] * x_ + phi_[1][1] * v_ + gamma_[1] * f;
    x_ = x;
    v_ = v;
}

} // namespace vde::analytic

namespace vde::analytic {

namespace {
constexpr int n6 = 6;
using M6 = double[n6][n6];

void multiply6(const M6 a, const M6 b, M6 out) {
    double r[n6][n6];
    for (int i = 0; i < n6; ++i)
        for (int j = 0; j < n6; ++j) {
            double sum = 0.0;
            for (int k = 0; k < n6; ++k) sum += a[i][k] * b[k][j];
            r[i][j] = sum;
        }
    for (int i = 0; i < n6; ++i)
        for (int j = 0; j < n6; ++j) out[i][j] = r[i][j];
}

// e^A for the augmented 6×6 system, by scaling and squaring with a Taylor series as expm above.
void expm6(const M6 a, M6 out) {
    double norm = 0.0;
    for (int i = 0; i < n6; ++i) {
        double row = 0.0;
        for (int j = 0; j < n6; ++j) row += std::fabs(a[i][j]);
        norm = std::fmax(norm, row);
    }
    int squarings = 0;
    while (norm > 0.5) {
        norm *= 0.5;
        ++squarings;
    }
    const double s = std::ldexp(1.0, -squarings);
    double as[n6][n6], sum[n6][n6] = {}, term[n6][n6] = {};
    for (int i = 0; i < n6; ++i) {
        for (int j = 0; j < n6; ++j) as[i][j] = a[i][j] * s;
        sum[i][i] = 1.0;
        term[i][i] = 1.0;
    }
    for (int n = 1; n <= 20; ++n) {
        multiply6(term, as, term);
        for (int i = 0; i < n6; ++i)
            for (int j = 0; j < n6; ++j) {
                term[i][j] /= n;
                sum[i][j] += term[i][j];
            }
    }
    for (int k = 0; k < squarings; ++k) multiply6(sum, sum, sum);
    for (int i = 0; i < n6; ++i)
        for (int j = 0; j < n6; ++j) out[i][j] = sum[i][j];
}
} // namespace

ExactQuarterCar::ExactQuarterCar(double ms, double mu, double ks, double cs, double kt, double ct, double h)
    : k_t_(kt), c_t_(ct) {
    if (!(ms > 0.0 && mu > 0.0 && ks > 0.0 && kt > 0.0 && cs >= 0.0 && ct >= 0.0 && h > 0.0))
        throw std::invalid_argument("ExactQuarterCar: needs masses > 0, stiffnesses > 0, dampings >= 0 and h > 0");
    // Augmented [[A, B], [0, 0]]·h: its exponential holds e^(A h) and ∫0..h e^(A s) ds·B.
    double m[n6][n6] = {};
    m[0][1] = 1.0;
    m[1][0] = -ks / ms;
    m[1][1] = -cs / ms;
    m[1][2] = ks / ms;
    m[1][3] = cs / ms;
    m[1][4] = 1.0 / ms; // f_s
    m[2][3] = 1.0;
    m[3][0] = ks / mu;
    m[3][1] = cs / mu;
    m[3][2] = -(ks + kt) / mu;
    m[3][3] = -(cs + ct) / mu;
    m[3][5] = 1.0 / mu; // f_u
    for (auto& row : m)
        for (double& x : row) x *= h;
    double e[n6][n6];
    expm6(m, e);
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) phi_[i][j] = e[i][j];
        gamma_[i][0] = e[i][4];
        gamma_[i][1] = e[i][5];
    }
}

void ExactQuarterCar::set(double zs, double vs, double zu, double vu) {
    x_[0] = zs;
    x_[1] = vs;
    x_[2] = zu;
    x_[3] = vu;
}

void ExactQuarterCar::step(double fs, double fu) {
    double next[4];
    for (int i = 0; i < 4; ++i) {
        next[i] = gamma_[i][0] * fs + gamma_[i][1] * fu;
        for (int j = 0; j < 4; ++j) next[i] += phi_[i][j] * x_[j];
    }
    for (int i = 0; i < 4; ++i) x_[i] = next[i];
}

} // namespace vde::analytic
