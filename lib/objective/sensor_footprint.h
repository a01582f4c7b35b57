// The sensor's information footprint K G(u) as a function of the squared
// distance u = |q - c|^2 between a position q and a map location c.
#ifndef VIGIL_OBJECTIVE_SENSOR_FOOTPRINT_H_
#define VIGIL_OBJECTIVE_SENSOR_FOOTPRINT_H_

#include <cmath>
#include <limits>
#include <optional>

namespace vigil::internal {

// G(u) = exp(-u / (2 sigma^2)) * s(u).  Without a range s = 1.  With range
// r, s is the quintic smootherstep in u over [(0.8 r)^2, r^2]: 1 below the
// band, 0 above it, C2 across both ends.  Working in u avoids a square root
// per event and keeps every derivative polynomial in u.
class SensorFootprint {
 public:
  SensorFootprint(double sigma, double gain, std::optional<double> range)
      : gain_(gain), inv_two_sigma2_(1.0 / (2.0 * sigma * sigma)) {
    if (range) {
      range2_ = *range * *range;
      band_start_ = 0.64 * range2_;
      inv_band_ = 1.0 / (range2_ - band_start_);
    }
  }

  bool has_range() const {
    return range2_ < std::numeric_limits<double>::infinity();
  }
  // Squared range (infinity without a range).  Events need u < range2().
  double range2() const { return range2_; }

  // K exp(-u / (2 sigma^2)): the footprint before the taper.
  double Gaussian(double u) const {
    return gain_ * std::exp(-u * inv_two_sigma2_);
  }

  // Returns K G(u) and sets *dg = d(K G)/du.
  double Value(double u, double* dg) const {
    return FromGaussian(u, Gaussian(u), dg);
  }

  // K G(u) with its first and second derivatives in u.
  double Value(double u, double* dg, double* ddg) const {
    return FromGaussian(u, Gaussian(u), dg, ddg);
  }

  // The same from e = Gaussian(u), bit for bit, without an exponential:
  // a pass that stored e recomputes the derivatives from it.
  double FromGaussian(double u, double e, double* dg) const {
    if (u <= band_start_) {
      *dg = -e * inv_two_sigma2_;
      return e;
    }
    double s, ds, dds;
    Taper(u, &s, &ds, &dds);
    *dg = e * (ds - s * inv_two_sigma2_);
    return e * s;
  }
  double FromGaussian(double u, double e, double* dg, double* ddg) const {
    const double a = inv_two_sigma2_;
    double s = 1.0, ds = 0.0, dds = 0.0;
    if (u > band_start_) Taper(u, &s, &ds, &dds);
    *dg = e * (ds - s * a);
    *ddg = e * (s * a * a - 2.0 * a * ds + dds);
    return e * s;
  }

 private:
  // Smootherstep s(t) = t^3 (10 - 15 t + 6 t^2), t = (r^2 - u) / band width,
  // and its derivatives with respect to u.
  void Taper(double u, double* s, double* ds, double* dds) const {
    const double t = (range2_ - u) * inv_band_;
    if (t <= 0.0) {
      *s = *ds = *dds = 0.0;
      return;
    }
    const double omt = 1.0 - t;
    *s = t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
    *ds = -30.0 * t * t * omt * omt * inv_band_;
    *dds = 60.0 * t * omt * (1.0 - 2.0 * t) * inv_band_ * inv_band_;
  }

  double gain_;
  double inv_two_sigma2_;
  double range2_ = std::numeric_limits<double>::infinity();
  double band_start_ = std::numeric_limits<double>::infinity();
  double inv_band_ = 0.0;
};

}  // namespace vigil::internal

#endif  // VIGIL_OBJECTIVE_SENSOR_FOOTPRINT_H_
