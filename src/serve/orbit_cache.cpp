#include "orbit_cache.h"

namespace glint::serve {

namespace {

// Whether an orbit computed for `a` is the one a render of `b` computes.
bool same_orbit_view(const escape::EscapeParams& a, const escape::EscapeParams& b) {
  return a.kind == b.kind && a.formula == b.formula && a.power == b.power && a.julia_re == b.julia_re &&
         a.julia_im == b.julia_im && a.view.re == b.view.re && a.view.im == b.view.im && a.view.zoom == b.view.zoom &&
         a.height == b.height && a.max_iterations == b.max_iterations;
}

}  // namespace

escape::ReferenceOrbit OrbitCache::own(const escape::EscapeParams& params) const {
  const std::lock_guard guard(lock_);
  for (const Entry& entry : entries_)
    if (same_orbit_view(entry.params, params) && escape::check_orbit_serves(entry.orbit, params)) return entry.orbit;
  return {};
}

escape::ReferenceOrbit OrbitCache::nearby(const escape::EscapeParams& params) const {
  const auto deep = escape::needs_reference_orbit(params);
  if (!deep || !*deep) return {};
  const std::lock_guard guard(lock_);
  for (const Entry& entry : entries_)
    if (escape::check_orbit_nearby(entry.orbit, params)) return entry.orbit;
  return {};
}

void OrbitCache::add(const escape::EscapeParams& params, const escape::ReferenceOrbit& orbit) {
  if (orbit.empty()) return;
  const std::size_t bytes = (orbit.length() + 1) * bytes_per_iteration;
  if (bytes > max_bytes_ || max_orbits_ == 0) return;
  const std::lock_guard guard(lock_);
  for (auto it = entries_.begin(); it != entries_.end(); ++it) {
    if (it->orbit.data() == orbit.data()) {
      bytes_ -= it->bytes;
      entries_.erase(it);
      break;
    }
  }
  while (!entries_.empty() && (entries_.size() >= max_orbits_ || bytes_ + bytes > max_bytes_)) {
    bytes_ -= entries_.back().bytes;
    entries_.pop_back();
  }
  entries_.push_front({params, orbit, bytes});
  bytes_ += bytes;
}

}  // namespace glint::serve
