// The thesis's measured figures the experiments print beside their own
// (spec sec. 5; host only).
#ifndef TURF_EVAL_THESIS_TABLES_HPP
#define TURF_EVAL_THESIS_TABLES_HPP

namespace turf {
namespace eval {

// Eq. 4.3.12 and 4.3.13: the thesis's fitted spreads of lambda (mm) and zeta
// (deg) at the distance l (mm).
inline double thesis_sigma_lambda(double l) { return 0.0002 * l * l - 0.0869 * l + 19.695; }
inline double thesis_sigma_zeta(double l) { return 0.0000007 * l * l + 0.0007 * l + 3.3993; }

// Sec. 5.3.1, experiment 1: penalty line 1 at 400 mm, -30 deg.
struct ThesisExp1 {
  double lambda_mean_mm, lambda_sd_mm, zeta_mean_deg, zeta_sd_deg;
};
constexpr ThesisExp1 kThesisExp1{366, 14.0, -27, 3.5};

// Table 5.1: d (-1: no robots), seen, other lines, lambda mean, sd, zeta mean, sd.
struct Table51Row {
  int d, seen, other;
  double lambda_mean, lambda_sd, zeta_mean, zeta_sd;
};
constexpr Table51Row kTable51[] = {
    {-1, 45, 10, 385, 29, -3.0, 3.1}, {0, 36, 16, 379, 22, -1.3, 4.1},   {50, 42, 16, 377, 30, -1.1, 5.3},
    {100, 35, 17, 382, 32, -2.4, 7.3}, {150, 33, 18, 399, 54, -2.8, 8.6}, {200, 32, 17, 376, 49, -1.4, 6.8},
    {250, 15, 8, 378, 28, -3.3, 4.0},
};

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_THESIS_TABLES_HPP
