"""Ground-truth data: locoid.synth.lti mirrors `locoid synth lti`."""

from locoid import _locoid


def lti(**options):
    """A random stable LTI system and its experiments, as `locoid synth lti` makes them: a
    locoid.Dataset whose `truth` is the system (with each experiment's true x0).

    Options, as the command's flags: states=4, inputs=2, outputs=3, experiments=3,
    samples=400, samples_max=None (= samples), pole_radius=0.95, min_pole_radius=0.3,
    snr=inf (dB), no_feedthrough=False, seed=1, input="white" (prbs, multisine, lowpass)."""
    return _locoid.synth_lti(**options)
