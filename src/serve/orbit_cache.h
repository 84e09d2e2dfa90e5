#pragma once
// The reference orbits of the last few deep views a stream rendered, kept so
// that the next view's preview need not wait for its own orbit: a zoom or a
// pan from one of them is drawn against that orbit (its centre inside the
// new view: escape::render_escape_time_nearby, which also reads the BLA
// table the orbit's own view built and keeps with it), as Kalles Fraktaler
// draws its previews, before the new view's own orbit is computed; a view
// asked again (another palette or colouring) finds its own orbit here.

#include <cstddef>
#include <deque>
#include <mutex>

#include <glint/escape/escape_time.h>
#include <glint/escape/reference_orbit.h>

namespace glint::serve {

class OrbitCache {
 public:
  // At most `max_orbits` orbits of at most `max_bytes` in all (each counted
  // at its largest, 96 bytes an iteration: the double, extended and 106-bit
  // copies); an orbit larger than that is not kept.
  OrbitCache(std::size_t max_orbits, std::size_t max_bytes) : max_orbits_(max_orbits), max_bytes_(max_bytes) {}

  // The orbit computed for exactly this view (the same set, centre, zoom,
  // height and iterations: the orbit the command computes, so a picture
  // rendered against it is the command's), or an empty one.
  escape::ReferenceOrbit own(const escape::EscapeParams& params) const;
  // The most recent orbit a preview of `params` can be drawn against
  // (escape::check_orbit_nearby), or an empty one.
  escape::ReferenceOrbit nearby(const escape::EscapeParams& params) const;
  // Keeps `orbit`, computed for `params`, as the most recent.
  void add(const escape::EscapeParams& params, const escape::ReferenceOrbit& orbit);

  static constexpr std::size_t bytes_per_iteration = 96;

 private:
  struct Entry {
    escape::EscapeParams params;
    escape::ReferenceOrbit orbit;
    std::size_t bytes = 0;
  };
  mutable std::mutex lock_;
  std::deque<Entry> entries_;  // the most recent first
  std::size_t bytes_ = 0;
  std::size_t max_orbits_, max_bytes_;
};

}  // namespace glint::serve
