// How a particle field goes into snapshots (host-only metadata, no Kokkos): its dataset name
// (nullptr: not written) and how the XDMF index shows it to ParaView (No: in the file for
// restarts, not shown).
#pragma once

namespace geosph {

struct FieldIo {
  enum class Shown : int { No, Geometry, Scalar, Vector, Tensor6 };
  const char* dataset = nullptr;
  Shown shown = Shown::No;
  bool optional = false;  // a restart without it still runs (recomputed; not bit-identical)
};

}  // namespace geosph
