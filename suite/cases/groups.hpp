/// @file
/// The groups of built-in cases, one file each (suite/cases/<group>.cpp), all registered the same
/// way: add_<group>_cases appends the group's cases to the battery in a fixed order and returns
/// its notes (one line per case it had to leave out, and why). builtin_battery (battery.hpp)
/// calls them in the battery's order.
#pragma once

#include "suite/cases/battery.hpp"

namespace locoid::suite {

/// Noise-free, order given or chosen by the default rule: every invariant to rounding error.
Notes add_exactness_cases(Battery& battery);

/// Markov error against N at 20 dB: the log-log slope of a consistent method (about -1/2).
Notes add_consistency_cases(Battery& battery);

/// Markov error against the SNR at fixed N (noise.cpp).
Notes add_noise_cases(Battery& battery);

/// K short experiments: multi-dataset exact, one concatenated record not.
Notes add_multi_dataset_cases(Battery& battery);

/// True D = 0: D fixed at 0 and D estimated.
Notes add_feedthrough_cases(Battery& battery);

/// Joint least squares beside eq. (11) for B and D.
Notes add_bd_method_cases(Battery& battery);

/// x0 by least squares beside eq. (16).
Notes add_x0_method_cases(Battery& battery);

/// n = 15 under noise: the default noise-floor rule beside SLICOT's largest gap.
Notes add_order_selection_cases(Battery& battery);

/// Lightly damped poles, short noisy records: no enforcement beside lmi, cg and pad.
Notes add_stability_cases(Battery& battery);

/// Output-only oscillators, m = 0 (output_only.cpp).
Notes add_output_only_cases(Battery& battery);

/// DaISy's CD player arm and power plant against SLICOT's published results, from
/// battery.data_dir/daisy (daisy.cpp). Adds nothing when the files are absent.
Notes add_daisy_cases(Battery& battery);

/// Learn the locomotion model, drive it with a held-out capture's pelvis trajectory and judge the
/// joint-angle error and footskate against the baselines of `locoid eval` (locomotion.cpp).
/// "locomotion/procedural" uses procedural trials (synthetic/walker.hpp); "locomotion/bandai" the
/// Bandai walks of battery.data_dir/mocap, and is left out (with a note) when they are absent.
/// Each fills CaseOutcome::plots["locomotion"] (docs/results_schema.md).
Notes add_locomotion_cases(Battery& battery);

/// Learn the locomotion model and walk it along artificial paths (lines at three speeds, a 60 s
/// line, arcs, an S-curve, a short path) as `locoid walk` does; judge the walks with the gait
/// metrics (synthesis.cpp). "synthesis/procedural" learns from procedural trials,
/// "synthesis/bandai" from the Bandai walks (left out, with a note, without them). Each fills
/// CaseOutcome::plots["synthesis"] and writes its walks' BVH files (CaseOutcome::files).
Notes add_synthesis_cases(Battery& battery);

/// Learn at the defaults from each shared capture set's training split (the Bandai styles and
/// actors, CMU 131, the procedural walker at 30/60/120 fps), walk the standard paths at the set's
/// speeds and judge the walks against its held-out captures (generality.cpp). The real sets are
/// left out, with one note, where their files are absent.
Notes add_generality_cases(Battery& battery);

}  // namespace locoid::suite
