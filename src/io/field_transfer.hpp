// Copies between a device field and a snapshot dataset (host), for every store (SPH particles,
// grains). Vectors of 2D cases become 3 columns (z = 0) so ParaView reads them as vectors; other
// tables keep their columns, in storage order unless `order` maps snapshot column k to storage
// column order[k] (the SPH stress tensors: storage xx yy zz xy xz yz, XDMF's Tensor6 order).
#pragma once
#include <Kokkos_Core.hpp>
#include <type_traits>

#include "core/field_io.hpp"
#include "io/snapshot.hpp"
#include "util/error.hpp"

namespace geosph {

template <class V>
int snapshot_columns(const V& view) {
  if constexpr (int(V::rank) == 1)
    return 1;
  else
    return (int(V::rank_dynamic) == 1 && view.extent(1) == 2) ? 3 : int(view.extent(1));
}

template <class V>
SnapshotField field_to_host(const V& view, int n, FieldIo io, const int* order = nullptr) {
  using T = typename V::non_const_value_type;
  SnapshotField f;
  f.name = io.dataset;
  f.shown = io.shown;
  f.integer = std::is_same<T, int>::value;
  f.cols = snapshot_columns(view);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
  std::vector<T> out(std::size_t(n) * f.cols, T(0));
  for (int i = 0; i < n; ++i) {
    if constexpr (int(V::rank) == 1)
      out[i] = h(i);
    else
      for (int k = 0; k < int(h.extent(1)); ++k)
        out[std::size_t(i) * f.cols + k] = h(i, order ? order[k] : k);
  }
  if constexpr (std::is_same<T, int>::value)
    f.ints = std::move(out);
  else
    f.real = std::move(out);
  return f;
}

template <class V>
void field_from_host(const SnapshotField& f, int n, const V& view, const int* order = nullptr) {
  using T = typename V::non_const_value_type;
  const std::vector<T>* in;
  if constexpr (std::is_same<T, int>::value)
    in = &f.ints;
  else
    in = &f.real;
  const int cols = snapshot_columns(view);
  if (f.cols != cols || in->size() != std::size_t(n) * cols)
    throw InputError("the snapshot's dataset '" + f.name + "' has " + std::to_string(f.cols) +
                     " columns where this case needs " + std::to_string(cols) + " (another case?)");
  auto h = Kokkos::create_mirror_view(view);
  for (int i = 0; i < n; ++i) {
    if constexpr (int(V::rank) == 1)
      h(i) = (*in)[i];
    else
      for (int k = 0; k < int(h.extent(1)); ++k)
        h(i, order ? order[k] : k) = (*in)[std::size_t(i) * cols + k];
  }
  Kokkos::deep_copy(view, h);
}

}  // namespace geosph
