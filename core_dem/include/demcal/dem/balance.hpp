#pragma once
// Where the owned multi-thread step cuts the bodies into ranges: toward equal measured time
// per range (each range's contact pass plus its body pass).
//
// Tried and left (session 23): cuts toward the least predicted step time, the slowest
// range's contact pass plus the slowest range's body pass (a barrier lies between them),
// with each range's work of each pass taken as spread evenly over its bodies. On the
// engine's 5k bench it was no faster; on a workload whose two passes are spread unlike each
// other it oscillated between two cuts 7 % off the optimum, because after a move a range's
// work is no longer even over it, and the model does not learn where the work lies.
#include <vector>

namespace demcal::dem::detail {

// Ranges r = 0..T-1 are [frac[r], frac[r+1]) of the bodies (frac[0] = 0, frac[T] = 1) and
// took time[r]. The work is taken as spread evenly within each range, and each cut moves
// half-way to where equal times would put it (half, so that noise in one window does not
// swing it). Returns false, leaving frac as it is, if the ranges are within 3 % of each other
// already (a new partition is not free), or a time or range is not usable (zero or not
// finite).
bool balance_cuts(std::vector<double>& frac, const std::vector<double>& time);

}  // namespace demcal::dem::detail
