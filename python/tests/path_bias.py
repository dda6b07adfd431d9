"""docs/python.md's Python sampler: the twin of its C++ plugin
(examples/sampler_plugin/path_bias_plugin.cpp).

It draws the same random numbers in the same order, so that a planner with either gives the same
graph bit for bit (test_python_sampler.py checks it); the sampler conformance suite runs it
(python_sampler_conformance_test.cpp) and BENCHMARKS.md compares their cost per call.
"""

# path_bias.py: a sampler written in Python
import numpy as np
import lesplan


class PathBiasSampler(lesplan.Sampler):
    """Gaussian samples around the best path, else Informed."""

    def __init__(self, sigma=0.1):
        if not sigma > 0:
            raise ValueError("sigma must be > 0, got %r" % sigma)
        self.sigma = sigma
        self.informed = lesplan.sampler("informed")

    def setup(self, view):
        self.informed.setup(view)
        self.lower, self.upper = view.lower, view.upper  # copies: they outlive the call

    def sample(self, view, rng):
        if not view.has_solution or rng.uniform01() < 0.5:
            return self.informed.sample(view, rng)
        # A random vertex of the best path, walked up from the goal, plus Gaussian noise.
        v = view.best_goal
        for _ in range(rng.uniform_index(32)):
            parent = view.parent(v)
            if parent < 0:
                break
            v = parent
        x = view.state(v) + self.sigma * rng.normal(len(self.lower))
        return np.minimum(np.maximum(x, self.lower), self.upper)
