// Perturbations of the samples of the ground-truth shapes: noise, removal, missing patches,
// a single-view scan, outliers and uneven density, each with a fixed seed.
#ifndef PSS_TEST_GROUND_TRUTH_PERTURBATIONS_H
#define PSS_TEST_GROUND_TRUTH_PERTURBATIONS_H

#include "ground_truth_shapes.h"

#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>

#include <CGAL/Kernel_traits.h>

#include <array>
#include <numeric>

namespace Ground_truth {

namespace internal {

// the lowest and the highest corner of the bounding box of `points` (not empty)
template <class Point>
std::pair<Vec3, Vec3> bounding_box(const std::vector<Point>& points)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  Vec3 lo = PSSI::to_vec3(Kernel(), points.front()), hi = lo;
  for(const Point& p : points)
  {
    const Vec3 v = PSSI::to_vec3(Kernel(), p);
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return std::make_pair(lo, hi);
}

} // namespace internal

// returns the length of the diagonal of the bounding box of `points`.
// points: the points
template <class Point>
double bounding_box_diagonal(const std::vector<Point>& points)
{
  if(points.empty()) return 0;
  const std::pair<internal::Vec3, internal::Vec3> box = internal::bounding_box(points);
  return (box.second - box.first).norm();
}

namespace internal {

inline double gaussian(CGAL::Random& rng)
{
  // Box-Muller; 1 - u avoids log(0)
  const double u = 1. - rng.get_double(0, 1), v = rng.get_double(0, 1);
  return std::sqrt(-2. * std::log(u)) * std::cos(2 * pi * v);
}

// a random permutation of 0..n-1 (Fisher-Yates with CGAL::Random)
inline std::vector<std::size_t> random_order(std::size_t n, CGAL::Random& rng)
{
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  for(std::size_t i = n; i > 1; --i)
    std::swap(order[i - 1], order[std::size_t(rng.get_int(0, int(i)))]);
  return order;
}

template <class GT>
Sample<GT> keep_points(const Sample<GT>& sample, const std::vector<char>& keep)
{
  Sample<GT> out;
  out.area = sample.area;
  for(std::size_t i = 0; i < sample.points.size(); ++i)
  {
    if(!keep[i]) continue;
    out.points.push_back(sample.points[i]);
    out.normals.push_back(sample.normals[i]);
    out.tubes.push_back(sample.tubes[i]);
  }
  return out;
}

// the mean distance to the 6 nearest neighbours (the average spacing h of the library)
template <class GT>
double average_spacing(const std::vector<typename GT::Point_3>& points)
{
  if(points.size() < 7) return 0;
  const PSSI::Neighbor_search<GT> search(points);
  double sum = 0;
  std::vector<std::size_t> nb;
  const GT traits;
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    search.k_nearest_of(i, 6, nb);
    const Vec3 p = PSSI::to_vec3(traits, points[i]);
    for(std::size_t j : nb) sum += (PSSI::to_vec3(traits, points[j]) - p).norm();
  }
  return sum / (6. * double(points.size()));
}

} // namespace internal

// adds Gaussian noise to every point: each coordinate is moved by an independent normal
// deviate of standard deviation `fraction` times the diagonal of the bounding box of the points.
// The normals are kept.
// sample: the sample
// fraction: the standard deviation, as a fraction of the bounding box diagonal
// seed: the seed of the `CGAL::Random` generator
template <class GT>
Sample<GT> add_gaussian_noise(const Sample<GT>& sample, double fraction, unsigned int seed = 11)
{
  const GT traits;
  const double sigma = fraction * bounding_box_diagonal(sample.points);
  CGAL::Random rng(seed);
  Sample<GT> out = sample;
  for(auto& p : out.points)
  {
    const internal::Vec3 v = PSSI::to_vec3(traits, p);
    const double dx = internal::gaussian(rng), dy = internal::gaussian(rng), dz = internal::gaussian(rng);
    p = PSSI::to_point(traits, internal::Vec3(v + sigma * internal::Vec3(dx, dy, dz)));
  }
  return out;
}

// removes round(`fraction` × n) points chosen uniformly at random.
// sample: the sample
// fraction: the fraction of the points to remove, in [0, 1]
// seed: the seed of the `CGAL::Random` generator
template <class GT>
Sample<GT> remove_uniformly(const Sample<GT>& sample, double fraction, unsigned int seed = 12)
{
  CGAL_precondition(fraction >= 0 && fraction <= 1);
  CGAL::Random rng(seed);
  const std::size_t n = sample.points.size();
  const std::size_t removed = std::size_t(std::llround(fraction * double(n)));
  const std::vector<std::size_t> order = internal::random_order(n, rng);
  std::vector<char> keep(n, 1);
  for(std::size_t i = 0; i < removed; ++i) keep[order[i]] = 0;
  return internal::keep_points(sample, keep);
}

// removes round(`fraction` × n) points in patches: a ball of radius `radius_factor` times
// the radius of the tube of its centre is placed on a random remaining point, and the points
// inside are removed, nearest to the centre first, until the fraction is reached (so the last
// ball may be partly emptied).
// shape: the shape of the sample (for the tube radii)
// sample: the sample
// fraction: the fraction of the points to remove, in [0, 1]
// radius_factor: the radius of a patch, in units of the local tube radius
// seed: the seed of the `CGAL::Random` generator
template <class GT>
Sample<GT> remove_patches(const Shape<GT>& shape, const Sample<GT>& sample, double fraction,
                          double radius_factor = 0.75, unsigned int seed = 13)
{
  CGAL_precondition(fraction >= 0 && fraction <= 1 && radius_factor > 0);
  typedef internal::Vec3 Vec3;
  const GT traits;
  CGAL::Random rng(seed);
  const std::size_t n = sample.points.size();
  const std::size_t target = std::size_t(std::llround(fraction * double(n)));
  std::vector<Vec3> p(n);
  for(std::size_t i = 0; i < n; ++i) p[i] = PSSI::to_vec3(traits, sample.points[i]);
  std::vector<char> keep(n, 1);
  std::vector<std::size_t> remaining(n);
  std::iota(remaining.begin(), remaining.end(), std::size_t(0));
  std::size_t removed = 0;
  while(removed < target && !remaining.empty())
  {
    const std::size_t c = remaining[std::size_t(rng.get_int(0, int(remaining.size())))];
    const std::size_t tube = sample.tubes[c];
    const double r = radius_factor * (tube < shape.tubes().size() ? shape.tubes()[tube].radius
                                                                  : shape.local_radius(sample.points[c]));
    std::vector<std::pair<double, std::size_t> > inside;
    for(std::size_t i : remaining)
    {
      const double d = (p[i] - p[c]).norm();
      if(d <= r) inside.emplace_back(d, i);
    }
    std::sort(inside.begin(), inside.end());
    for(const auto& e : inside)
    {
      if(removed == target) break;
      keep[e.second] = 0;
      ++removed;
    }
    std::vector<std::size_t> still;
    for(std::size_t i : remaining) if(keep[i]) still.push_back(i);
    remaining.swap(still);
  }
  return internal::keep_points(sample, keep);
}

// keeps the points that a scanner far away in the direction `view` sees.
//
// A point whose normal faces away from the viewpoint (negative dot product with `view`) is
// hidden by the surface itself: on a closed surface the ray towards the viewer leaves the solid
// through another sample. The other points go through a depth buffer: they are projected
// orthogonally on a plane perpendicular to `view` and binned into square cells of side 3h
// (h: the mean distance to the 6 nearest neighbours, so that the front surface covers every
// cell), and a point is kept when its depth exceeds the nearest depth of its cell by at most
// (2 + min(8, tan θ)) cells, θ being the angle between its normal and `view`: on a surface
// sloped by θ the samples of one cell span a depth of up to one cell times tan θ, so only a
// sample clearly in front of the point, on another part of the shape, hides it. Points with a
// null normal (outliers) go through the depth buffer only, with a tolerance of 2 cells.
// sample: the sample
// view: the direction from the shape to the viewpoint (need not be unit)
template <class GT>
Sample<GT> single_view_scan(const Sample<GT>& sample, const std::array<double, 3>& view = {{1, 0.6, 0.8}})
{
  typedef internal::Vec3 Vec3;
  const GT traits;
  const std::size_t n = sample.points.size();
  if(n == 0) return sample;
  const Vec3 v = Vec3(view[0], view[1], view[2]).normalized();
  const Vec3 a = internal::unit_orthogonal(v), b = v.cross(a);
  const double cell = 3 * internal::average_spacing<GT>(sample.points);
  std::vector<Vec3> uvw(n);
  double umin = (std::numeric_limits<double>::max)(), vmin = umin;
  for(std::size_t i = 0; i < n; ++i)
  {
    const Vec3 p = PSSI::to_vec3(traits, sample.points[i]);
    uvw[i] = Vec3(p.dot(a), p.dot(b), -p.dot(v));  // depth: smaller is nearer to the viewer
    umin = (std::min)(umin, uvw[i][0]);
    vmin = (std::min)(vmin, uvw[i][1]);
  }
  std::vector<std::pair<long, long> > key(n);
  std::vector<std::size_t> order(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    key[i] = std::make_pair(long(std::floor((uvw[i][0] - umin) / cell)), long(std::floor((uvw[i][1] - vmin) / cell)));
    order[i] = i;
  }
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return key[x] < key[y]; });
  std::vector<char> keep(n, 0);
  for(std::size_t begin = 0; begin < n; )
  {
    std::size_t end = begin;
    double nearest = (std::numeric_limits<double>::max)();
    while(end < n && key[order[end]] == key[order[begin]]) { nearest = (std::min)(nearest, uvw[order[end]][2]); ++end; }
    for(std::size_t k = begin; k < end; ++k)
    {
      const std::size_t i = order[k];
      const Vec3 normal = PSSI::to_vec3(traits, sample.normals[i]);
      const double length = normal.norm(), cosine = length > 0 ? normal.dot(v) / length : 1.;
      if(cosine < 0) continue;  // facing away: hidden by the surface itself
      const double slope = cosine > 0 ? (std::min)(8., std::sqrt((std::max)(0., 1 - cosine * cosine)) / cosine) : 8.;
      if(uvw[i][2] <= nearest + (2 + slope) * cell) keep[i] = 1;
    }
    begin = end;
  }
  return internal::keep_points(sample, keep);
}

// adds round(`fraction` × n) outliers drawn uniformly in the bounding box of the points
// (null normals, no tube).
// sample: the sample
// fraction: the number of outliers, as a fraction of the number of points
// seed: the seed of the `CGAL::Random` generator
template <class GT>
Sample<GT> add_outliers(const Sample<GT>& sample, double fraction, unsigned int seed = 14)
{
  CGAL_precondition(fraction >= 0);
  Sample<GT> out = sample;
  if(sample.points.empty()) return out;
  const std::pair<internal::Vec3, internal::Vec3> box = internal::bounding_box(sample.points);
  const internal::Vec3& lo = box.first;
  const internal::Vec3& hi = box.second;
  CGAL::Random rng(seed);
  const std::size_t count = std::size_t(std::llround(fraction * double(sample.points.size())));
  for(std::size_t i = 0; i < count; ++i)
  {
    const double x = rng.get_double(lo[0], hi[0]), y = rng.get_double(lo[1], hi[1]), z = rng.get_double(lo[2], hi[2]);
    out.points.push_back(internal::make_point<GT>(x, y, z));
    out.normals.push_back(GT().construct_vector_3_object()(0, 0, 0));
    out.tubes.push_back(Sample<GT>::no_tube);
  }
  return out;
}

// makes one half of the sample sparser than the other: the bounding box is cut in two at
// the middle of its longest side, and round(`fraction` × m) of the m points of the upper half
// are removed uniformly at random (`fraction` = 0.75 makes the lower half 4 times denser).
// sample: the sample
// fraction: the fraction of the points of the upper half to remove, in [0, 1]
// seed: the seed of the `CGAL::Random` generator
template <class GT>
Sample<GT> uneven_density(const Sample<GT>& sample, double fraction = 0.75, unsigned int seed = 15)
{
  CGAL_precondition(fraction >= 0 && fraction <= 1);
  const GT traits;
  const std::size_t n = sample.points.size();
  if(n == 0) return sample;
  const std::pair<internal::Vec3, internal::Vec3> box = internal::bounding_box(sample.points);
  const internal::Vec3& lo = box.first;
  const internal::Vec3& hi = box.second;
  int axis = 0;
  for(int k = 1; k < 3; ++k) if(hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
  const double middle = 0.5 * (lo[axis] + hi[axis]);
  std::vector<std::size_t> upper;
  for(std::size_t i = 0; i < n; ++i)
    if(PSSI::to_vec3(traits, sample.points[i])[axis] > middle) upper.push_back(i);
  CGAL::Random rng(seed);
  const std::vector<std::size_t> order = internal::random_order(upper.size(), rng);
  const std::size_t removed = std::size_t(std::llround(fraction * double(upper.size())));
  std::vector<char> keep(n, 1);
  for(std::size_t k = 0; k < removed; ++k) keep[upper[order[k]]] = 0;
  return internal::keep_points(sample, keep);
}

// the perturbations of the quality suite.
enum class Perturbation_kind {
  None,            // the clean sample
  Gaussian_noise,  // `add_gaussian_noise()`; amount: σ as a fraction of the bounding box diagonal
  Uniform_removal, // `remove_uniformly()`; amount: the fraction removed
  Missing_patches, // `remove_patches()`; amount: the fraction removed
  Single_view,     // `single_view_scan()`; amount: unused
  Outliers,        // `add_outliers()`; amount: the number of outliers as a fraction of the points
  Uneven_density   // `uneven_density()`; amount: the fraction removed from the upper half
};

// a perturbation of a sample: its kind, its amount and its seed.
struct Perturbation
{
  Perturbation_kind kind = Perturbation_kind::None; // the kind
  double amount = 0;                                // the amount (see `Perturbation_kind`)
  unsigned int seed = 1;                            // the seed of the random choices

  // returns a short name, such as "noise 0.3%" or "patches 20%"
  std::string name() const
  {
    std::ostringstream s;
    const double percent = 100 * amount;
    switch(kind)
    {
      case Perturbation_kind::None: return "clean";
      case Perturbation_kind::Gaussian_noise: s << "noise " << percent << "%"; break;
      case Perturbation_kind::Uniform_removal: s << "removal " << percent << "%"; break;
      case Perturbation_kind::Missing_patches: s << "patches " << percent << "%"; break;
      case Perturbation_kind::Single_view: return "single view";
      case Perturbation_kind::Outliers: s << "outliers " << percent << "%"; break;
      case Perturbation_kind::Uneven_density: s << "uneven density x" << 1. / (1. - amount); break;
    }
    return s.str();
  }
};

// returns the perturbations of the quality suite: clean, 0.3%, 1% and 2% noise, 10%, 20% and
// 40% uniform removal, 10%, 20% and 40% missing patches, single view, 1% and 5% outliers, and
// one half 5 times denser than the other.
inline std::vector<Perturbation> all_perturbations()
{
  return {{Perturbation_kind::None, 0, 1},
          {Perturbation_kind::Gaussian_noise, 0.003, 11},
          {Perturbation_kind::Gaussian_noise, 0.01, 16},
          {Perturbation_kind::Gaussian_noise, 0.02, 21},
          {Perturbation_kind::Uniform_removal, 0.1, 17},
          {Perturbation_kind::Uniform_removal, 0.2, 12},
          {Perturbation_kind::Uniform_removal, 0.4, 18},
          {Perturbation_kind::Missing_patches, 0.1, 19},
          {Perturbation_kind::Missing_patches, 0.2, 13},
          {Perturbation_kind::Missing_patches, 0.4, 20},
          {Perturbation_kind::Single_view, 0, 1},
          {Perturbation_kind::Outliers, 0.01, 14},
          {Perturbation_kind::Outliers, 0.05, 22},
          {Perturbation_kind::Uneven_density, 0.8, 15}};
}

// applies `perturbation` to `sample` and returns the result.
// shape: the shape of the sample
// sample: the sample
// perturbation: the perturbation
template <class GT>
Sample<GT> perturb(const Shape<GT>& shape, const Sample<GT>& sample, const Perturbation& perturbation)
{
  switch(perturbation.kind)
  {
    case Perturbation_kind::Gaussian_noise: return add_gaussian_noise(sample, perturbation.amount, perturbation.seed);
    case Perturbation_kind::Uniform_removal: return remove_uniformly(sample, perturbation.amount, perturbation.seed);
    case Perturbation_kind::Missing_patches: return remove_patches(shape, sample, perturbation.amount, 0.75, perturbation.seed);
    case Perturbation_kind::Single_view: return single_view_scan(sample);
    case Perturbation_kind::Outliers: return add_outliers(sample, perturbation.amount, perturbation.seed);
    case Perturbation_kind::Uneven_density: return uneven_density(sample, perturbation.amount, perturbation.seed);
    default: return sample;
  }
}

} // namespace Ground_truth

#endif // PSS_TEST_GROUND_TRUTH_PERTURBATIONS_H
