#pragma once
// Where the owned multi-thread step cuts the bodies into ranges. A step runs two passes with
// a barrier between them (the contact pass, then the body pass), so it takes the slowest
// range's contact pass plus the slowest range's body pass. The two passes' work is not spread
// alike over the bodies (the wall-near bodies cost the body pass more, the crossing slots
// cost the contact pass of the range that holds their far end), so cuts that make the ranges'
// total times equal can leave both passes unequal.
#include <vector>

namespace demcal::dem::detail {

// Ranges r = 0..T-1 are [frac[r], frac[r+1]) of the bodies (frac[0] = 0, frac[T] = 1);
// contact[r] and body[r] are the times range r took in each pass. Each range's work is taken
// as spread evenly over its bodies.

// The model's step time (slowest contact pass + slowest body pass) for the cuts `cuts`.
double predicted_step_time(const std::vector<double>& frac, const std::vector<double>& contact,
                           const std::vector<double>& body, const std::vector<double>& cuts);

// Moves the cuts half-way (so that noise in one window does not swing them) toward the cuts
// to which the model gives the least step time. Returns false, leaving frac as it is, when
// the current cuts are predicted within 2 % of that (a new partition is not free; 0.5 % was
// no faster: 5k bench, session 23), or a time or range is not usable (zero or not finite).
bool balance_phase_cuts(std::vector<double>& frac, const std::vector<double>& contact,
                        const std::vector<double>& body);

}  // namespace demcal::dem::detail
