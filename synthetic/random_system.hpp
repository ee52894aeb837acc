/// @file
/// Ground-truth LTI systems and experiments for testing identifiers. Everything is drawn from an
/// explicit, seeded std::mt19937_64 so a case is reproduced by its seed alone.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "reference/enum_names.hpp"
#include "reference/ident/state_space.hpp"

namespace locoid::synthetic {

struct SystemSpec {
  Eigen::Index n = 4, m = 2, p = 3;
  double max_pole_radius = 0.95;  ///< every pole has |z| <= this (may be >= 1 for unstable tests)
  double min_pole_radius = 0.3;   ///< pole moduli are spread uniformly in [min, max]
  double complex_fraction = 0.5;  ///< fraction of poles placed in complex-conjugate pairs
  bool feedthrough = true;        ///< false gives D = 0
  double state_basis_condition = 10.0;  ///< condition number of the similarity T in A = T J T^-1
};

/// A random system with exactly the requested pole layout, controllable and observable.
/// Throws std::invalid_argument on n < 1, m < 0, p < 1, radii outside (0, inf) or min > max.
///
/// Poles: round(complex_fraction n / 2) conjugate pairs r e^{+-j theta}, theta uniform in
/// [0.05, pi - 0.05], the rest real with a random sign. The first pole drawn has modulus exactly
/// max_pole_radius (so spectral_radius(A) == max_pole_radius); the other moduli are uniform in
/// [min_pole_radius, max_pole_radius]. A = T J T^-1, J the real block-diagonal form of the poles
/// (blocks [a b; -b a]), T = U diag(s) V^T with Haar-random orthogonal U, V and s log-spaced
/// from 1 to state_basis_condition (so cond_2(T) is exactly that). B, C and (if feedthrough) D
/// are dense with i.i.d. N(0, 1) entries. Controllability and observability are checked with the
/// PBH test at each pole, sigma_min([A - lambda I, B]) and sigma_min([A - lambda I; C]) relative to
/// ||[A B]|| and ||[A; C]|| must exceed 1e-6 (the Krylov matrix [B AB ...] is itself badly
/// conditioned for n ~ 20 even when the system is comfortably controllable, so its minimum
/// singular value is not a usable test). A draw that fails is redrawn; after 100 failures (e.g.
/// m = 1 with more than two real poles of one modulus) it throws std::invalid_argument.
/// m = 0 gives an output-only system (B n x 0, D p x 0) checked for observability only.
StateSpaceModel random_system(std::mt19937_64& rng, const SystemSpec& spec);

enum class InputKind { kWhiteGaussian, kPrbs, kMultisine, kLowPass };
/// The one spelling of each kind: to_string, --input, the data file's input attribute, JSON.
constexpr std::array<EnumName<InputKind>, 4> enum_names(InputKind) {
  return {{{InputKind::kWhiteGaussian, "white"},
           {InputKind::kPrbs, "prbs"},
           {InputKind::kMultisine, "multisine"},
           {InputKind::kLowPass, "lowpass"}}};
}

/// Knobs of the input signals; the defaults are what make_input(rng, kind, m, N) uses.
struct InputOptions {
  /// PRBS: a random +-1 level is held for this many samples (the first hold is shortened to a
  /// random length in [1, prbs_hold] so the switching grid does not always start at t = 0). A
  /// hold of 1 is white binary noise; a hold of h has the sinc^2 spectrum of a zero-order hold,
  /// zero only at 2 pi k / h, so it stays persistently exciting of any order.
  Eigen::Index prbs_hold = 3;
  /// Multisine: at most this many cosines of equal amplitude and independent uniform phases on
  /// the DFT bins k = 1 .. floor((N-1)/2) of the record (evenly thinned when there are more bins),
  /// so the signal is exactly periodic over the record and its DFT is zero off those bins.
  Eigen::Index multisine_max_lines = 128;
  /// Low-pass: white Gaussian noise through a 2nd-order Butterworth filter (bilinear transform,
  /// -3 dB at this frequency in rad/sample, in (0, pi)), after a burn-in of max(200,
  /// 20 / cutoff) samples so that the filter's start-up transient is gone.
  double low_pass_cutoff_rad = 0.25 * 3.14159265358979323846;
};

/// An m x N input signal of unit variance per channel: every channel is shifted to zero sample
/// mean and scaled to unit sample variance (divisor N). A channel that comes out constant (N < 2,
/// or a PRBS that never switches) is returned as zeros. Throws std::invalid_argument on m < 0,
/// N < 0 or bad options.
Eigen::MatrixXd make_input(std::mt19937_64& rng,
                           InputKind kind,
                           Eigen::Index m,
                           Eigen::Index N,
                           const InputOptions& options);
Eigen::MatrixXd make_input(std::mt19937_64& rng, InputKind kind, Eigen::Index m, Eigen::Index N);

struct ExperimentSpec {
  Eigen::Index experiments = 3;
  Eigen::Index samples_min = 400;  ///< N_j drawn uniformly in [samples_min, samples_max]
  Eigen::Index samples_max = 400;
  InputKind input = InputKind::kWhiteGaussian;
  double snr_db = std::numeric_limits<double>::infinity();  ///< per output channel; inf = no noise
  double x0_scale = 1.0;            ///< x0 ~ N(0, x0_scale^2 I) independently per experiment
  InputOptions input_options = {};  ///< passed to make_input
};

/// Experiments of a known system, with what they were made from.
struct SyntheticData {
  std::vector<Experiment> experiments;   ///< y with noise (if any)
  std::vector<Eigen::VectorXd> x0;       ///< the true initial states
  std::vector<Eigen::MatrixXd> y_clean;  ///< noise-free outputs, p x N_j
  StateSpaceModel truth;  ///< the system that made them (for sinusoid_experiments, its realization)
};

/// Simulates spec.experiments records of `truth`, adding white output noise so that each channel
/// has the given SNR (10 log10 of signal power over noise power, per channel and experiment).
/// Signal power is the mean square of the noise-free channel (free response included); the noise
/// is i.i.d. Gaussian with variance power / 10^(snr_db / 10), so the achieved SNR is random, with
/// a relative spread of the noise power of about sqrt(2 / N_j). For each experiment in turn the
/// draws are: N_j, x0, the input, the noise. Throws std::invalid_argument on an invalid truth,
/// experiments < 1, samples_min < 1, samples_min > samples_max, a NaN or -inf SNR, or a negative
/// or non-finite x0_scale.
SyntheticData simulate_experiments(const StateSpaceModel& truth,
                                   std::mt19937_64& rng,
                                   const ExperimentSpec& spec);

/// A whole seeded problem: random_system(rng, system) then simulate_experiments(truth, rng,
/// experiments), both from one std::mt19937_64 seeded with `seed` (the order fixes the draws).
SyntheticData random_problem(std::uint64_t seed,
                             const SystemSpec& system,
                             const ExperimentSpec& experiments);

/// Output-only data: a sum of sinusoids with the given frequencies (rad/sample) and per-sample
/// decay factors (1 = constant amplitude), p channels with random phases and mixing.
///
/// y_t = M [a r_1^t cos(w_1 t + phi_1); ...; a r_q^t cos(w_q t + phi_q)] with a = spec.x0_scale,
/// one p x q mixing M (i.i.d. N(0, 1)) for all experiments and phases uniform in [0, 2 pi) drawn
/// per experiment. Each u is 0 x N_j. `truth` is the minimal realization z_{t+1} = A z_t,
/// y_t = C z_t: a block r [cos w, -sin w; sin w, cos w] with state a r^t [cos(w t + phi);
/// sin(w t + phi)] for 0 < w < pi, and a 1 x 1 block (+-r) with state a r^t cos(phi) for w = 0
/// or w = pi; C = M on the cosine states, 0 on the sine states. x0 is reported in that
/// realization. Noise follows spec.snr_db as in simulate_experiments (spec.input is ignored).
/// Throws std::invalid_argument unless the lists have the same, non-zero length, each w is in
/// [0, pi], each r is positive and finite, the (w, r) pairs are distinct (else the realization
/// would not be minimal) and p >= 1.
SyntheticData sinusoid_experiments(std::mt19937_64& rng,
                                   const std::vector<double>& frequencies_rad,
                                   const std::vector<double>& decay,
                                   Eigen::Index p,
                                   const ExperimentSpec& spec);

inline const char* to_string(InputKind kind) { return enum_name(kind); }

}  // namespace locoid::synthetic
