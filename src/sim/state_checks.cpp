// The end of a step: the scan of the SPH state (speeds, accelerations, the first bad particle),
// particles that left the domain removed and reported, and bad or unpaired grains named.
#include <cmath>
#include <sstream>

#include "sim/system.hpp"
#include "util/error.hpp"

namespace geosph {

template <int D>
std::vector<EscapedParticle> System<D>::take_escaped() {
  std::vector<EscapedParticle> out;
  out.swap(escaped_log_);
  return out;
}

template <int D>
bool System<D>::remove_escaped() {
  IntView flag("geosph::escaped_flag", P_.n);  // rare event: allocated only when a particle is out
  const int k = flag_escaped(P_, grid_, flag);
  if (k == 0) return false;
  auto fh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), flag);
  auto xh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P_.x);
  auto vh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P_.v);
  auto rh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P_.rho);
  EscapedParticle last;
  for (int i = 0; i < P_.n; ++i) {
    if (!fh(i)) continue;
    EscapedParticle e;
    e.time = time_;
    e.kind = i < P_.soil_end() ? Kind::Soil : Kind::Fluid;
    for (int a = 0; a < D; ++a) {
      e.x[a] = xh(i, a);
      e.v[a] = vh(i, a);
    }
    e.rho = rh(i);
    escaped_log_.push_back(e);
    last = e;
  }
  int soil_removed = 0;
  pass(passes::remove_escaped, [&] { soil_removed = remove_particles(P_, flag); });
  rows_stale_ = true;
  escaped_soil_ += soil_removed;
  escaped_fluid_ += k - soil_removed;
  const int total = escaped_soil_ + escaped_fluid_;
  if (total > case_.max_escaped_fraction * moving_made_) {
    std::ostringstream s;
    s << "step " << step_ << " (t = " << time_ << " s): " << total
      << " soil and fluid particles have left the domain (" << escaped_soil_ << " soil, "
      << escaped_fluid_
      << " fluid), more than [domain] max_escaped_fraction = " << case_.max_escaped_fraction
      << " of the " << moving_made_ << " the case made; the last "
      << (last.kind == Kind::Soil ? "soil" : "fluid") << " one at x = (";
    for (int a = 0; a < D; ++a) s << (a ? ", " : "") << last.x[a];
    s << "), v = (";
    for (int a = 0; a < D; ++a) s << (a ? ", " : "") << last.v[a];
    s << "), rho = " << last.rho << ". A leak through a wall, or a domain too small.";
    throw RunError(s.str());
  }
  return true;
}

template <int D>
void System<D>::check_state() {
  pass(passes::finish, [&] { scan_ = scan_particles(P_, grid_, motions_.extent(0) > 0); });
  if (scan_.bad < 0) return;
  if (case_.remove_escaped && scan_.bad >= P_.soil_begin() && remove_escaped()) {
    scan_ = scan_particles(P_, grid_, motions_.extent(0) > 0);  // speeds without the removed
    if (scan_.bad < 0) return;
  }
  const int i = scan_.bad;
  auto xi = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                Kokkos::subview(P_.x, i, Kokkos::ALL));
  auto vi = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                Kokkos::subview(P_.v, i, Kokkos::ALL));
  auto ri = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(P_.rho, i));
  std::ostringstream s;
  s << "step " << step_ << " (t = " << time_ << " s): "
    << (i < P_.n_wall       ? "wall"
        : i < P_.soil_end() ? "soil"
                            : "fluid")
    << " particle " << i << " went bad: x = (";
  for (int a = 0; a < D; ++a) s << (a ? ", " : "") << xi(a);
  s << "), v = (";
  for (int a = 0; a < D; ++a) s << (a ? ", " : "") << vi(a);
  s << "), rho = " << ri() << ". ";
  bool finite = std::isfinite(double(ri()));
  for (int a = 0; a < D; ++a)
    finite = finite && std::isfinite(double(xi(a))) && std::isfinite(double(vi(a)));
  finite = finite && double(ri()) > 0;
  s << (finite
            ? (i < P_.n_wall ? "A moving wall left the domain: enlarge [domain] to hold its path."
                             : "It left the domain (a leak through a wall, or a domain too small; "
                               "[domain] escaped = \"remove\" removes such particles).")
            : "Its state is not finite or its density not positive (an unstable time step: lower "
              "sph.cfl?).");
  throw RunError(s.str());
}

template <int D>
void System<D>::fail_on_unpaired(int i) const {
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(G_.id, i));
  std::ostringstream m;
  m << "t = " << time_ << " s (step " << step_ << "): grain " << id()
    << " lists a partner whose contact row does not list it back (a one-sided pair; "
    << "a restart's contact table or the neighbour table is inconsistent)";
  throw RunError(m.str());
}

template <int D>
void System<D>::fail_on_bad_grain() {
  const int i = first_bad_grain(G_, gp_);
  if (i < 0) return;
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                               Kokkos::subview(G_.x, i, Kokkos::ALL()));
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                               Kokkos::subview(G_.v, i, Kokkos::ALL()));
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(G_.id, i));
  std::ostringstream m;
  m << "t = " << time_ << " s (step " << step_ << "): grain " << id()
    << " is not finite or left the domain: x = (";
  for (int a = 0; a < D; ++a) m << (a ? ", " : "") << x(a);
  m << "), v = (";
  for (int a = 0; a < D; ++a) m << (a ? ", " : "") << v(a);
  m << ") (time step too large for the contact stiffness? [dem] dt_factor)";
  throw RunError(m.str());
}

#define GEOSPH_CHECKS(D)                                           \
  template std::vector<EscapedParticle> System<D>::take_escaped(); \
  template bool System<D>::remove_escaped();                       \
  template void System<D>::check_state();                          \
  template void System<D>::fail_on_unpaired(int) const;            \
  template void System<D>::fail_on_bad_grain();
GEOSPH_CHECKS(2)
GEOSPH_CHECKS(3)

}  // namespace geosph
