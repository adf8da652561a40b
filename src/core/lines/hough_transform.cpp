// Thesis sec. 2.3.3 (2)-(4): two accumulators, 90 angles x 1 px, each point
// voting once per angle; the maximum cell of each. Voting order and cost:
// docs/lines.md ("Hough transform"). The passes are the windowed Hough's
// with every point in every window (hough_kernel::vote_windows).
#include "hough_kernel.hpp"
#include "turf/lines.hpp"

namespace turf {

Status hough_transform(const EdgePoints& points, HoughWorkspace* workspace, HoughPeak peaks[kPolarities]) noexcept {
  return hough_kernel::vote_windows(nullptr, points, workspace, peaks);
}

}  // namespace turf
