//! Vertical receptance H33: Timoshenko (or Euler–Bernoulli) rail on pad–sleeper–ballast (`docs/model/track.md` §2).
