#include "case/dem_case.hpp"

#include <cmath>

namespace geosph {

namespace {
int grain_material(Section& s, const Case& c) {
  const std::string name = s.text("material");
  for (std::size_t k = 0; k < c.dem.materials.size(); ++k)
    if (c.dem.materials[k].name == name) return int(k);
  s.fail("material", "'" + name + "' is not a grain material in [materials] (model = \"grain\")");
}
}  // namespace

void read_grain_material(Section& m, Case& c, const std::string& name) {
  GrainMaterialSpec g;
  g.name = name;
  g.rigid = m.boolean("rigid", false);
  if (g.rigid) {
    g.density = m.number("density", 0.0);
    g.nu = m.number("nu", 0.0);
  } else {
    g.density = m.number("density");
    if (!(g.density > 0)) m.fail("density", "must be > 0 (kg/m^3)");
    g.E = m.number("E");
    if (!(g.E > 0)) m.fail("E", "Young's modulus must be > 0 (Pa)");
    g.nu = m.number("nu");
    if (!(g.nu > -1 && g.nu < 0.5)) m.fail("nu", "Poisson's ratio must lie in (-1, 0.5)");
  }
  c.dem.materials.push_back(g);
}

void read_grain_region(Section& r, Case& c, const std::string& name) {
  GrainRegionSpec g;
  g.name = name;
  if (r.text("type") != "box") r.fail("type", "grains fill boxes (type = \"box\")");
  g.material = grain_material(r, c);
  if (c.dem.materials[g.material].rigid)
    r.fail("material", "rigid materials are for walls, not grains");
  const int D = c.dimension;
  g.min = r.numbers("min", D);
  g.max = r.numbers("max", D);
  for (int a = 0; a < D; ++a)
    if (!(g.max[a] > g.min[a])) r.fail("max", "must exceed min on every axis");
  const std::string packing = r.text("packing", "lattice");
  if (packing == "lattice")
    g.lattice = true;
  else if (packing == "random")
    g.lattice = false;
  else
    r.fail("packing",
           "must be \"lattice\" (cubic, spacing dp) or \"random\" (non-overlapping insertion)");
  const std::string dist = r.text("size_distribution", "single");
  if (dist == "single") {
    g.diameters = {r.number("diameter")};
  } else if (dist == "uniform") {
    g.diameters = r.numbers("diameters", 2);
    g.uniform = true;
    if (!(g.diameters[1] > g.diameters[0]))
      r.fail("diameters", "a uniform range [min, max] needs max > min");
  } else if (dist == "list") {
    g.diameters = r.numbers("diameters", -1);
    if (g.diameters.empty()) r.fail("diameters", "give at least one diameter");
  } else {
    r.fail("size_distribution",
           "must be \"single\" (diameter), \"uniform\" (diameters = [min, max]) or \"list\" "
           "(diameters = [...])");
  }
  for (double d : g.diameters)
    if (!(d > 0)) r.fail(dist == "single" ? "diameter" : "diameters", "diameters must be > 0 (m)");
  if (g.lattice) {
    if (dist != "single")
      r.fail("size_distribution", "a lattice packing takes one diameter; use packing = \"random\"");
    // a slight overlap is allowed (the peers' settle starts at 0.999 d); more would explode
    if (g.diameters[0] > 1.01 * c.dp)
      r.fail("diameter",
             "exceeds the lattice spacing dp by more than 1 %: neighbouring grains would start "
             "deeply overlapped");
  } else {
    g.count = r.integer("count", 0);
    if (g.count <= 0) r.fail("count", "random packing needs count > 0 (grains to insert)");
    g.seed = unsigned(r.integer("seed", 1));
  }
  g.velocity = r.numbers("velocity", D, std::vector<double>(D, 0.0));
  const int W = D == 3 ? 3 : 1;
  g.spin = r.numbers("spin", W, std::vector<double>(W, 0.0));
  c.dem.regions.push_back(g);
}

void read_grain_wall(Section& r, Case& c, const std::string& name) {
  GrainWallSpec w;
  w.name = name;
  const std::string kind = r.text("kind", "wall");
  if (kind != "wall") r.fail("kind", "a plane is a wall of the grains (kind = \"wall\")");
  w.material = grain_material(r, c);
  const int D = c.dimension;
  w.point = r.numbers("point", D);
  w.normal = r.numbers("normal", D);
  double len = 0;
  for (double x : w.normal) len += x * x;
  len = std::sqrt(len);
  if (!(len > 0)) r.fail("normal", "must not be zero (it points into the grains)");
  for (double& x : w.normal) x /= len;
  w.velocity = r.numbers("velocity", D, std::vector<double>(D, 0.0));
  c.dem.walls.push_back(w);
}

void read_grain_box(Section& r, Case& c, const std::string& name) {
  GrainBoxSpec& b = c.dem.box;
  if (b.active)
    r.fail("type", "a case holds one box_walls specimen (already [geometry." + b.name + "])");
  b.active = true;
  b.name = name;
  b.material = grain_material(r, c);
  const int D = c.dimension;
  b.min = r.numbers("min", D);
  b.max = r.numbers("max", D);
  for (int a = 0; a < D; ++a)
    if (!(b.max[a] > b.min[a])) r.fail("max", "must exceed min on every axis");
  const std::vector<std::string> modes = r.texts("control");
  if (int(modes.size()) != D)
    r.fail("control", "gives one control per axis (\"stress\", \"strain_rate\" or \"fixed\")");
  b.stress = r.numbers("stress", D, std::vector<double>(D, 0.0));
  b.strain_rate = r.numbers("strain_rate", D, std::vector<double>(D, 0.0));
  bool servo = false;
  for (int a = 0; a < D; ++a) {
    if (modes[a] == "fixed")
      b.mode.push_back(0);
    else if (modes[a] == "stress")
      b.mode.push_back(1);
    else if (modes[a] == "strain_rate")
      b.mode.push_back(2);
    else
      r.fail("control",
             "must be \"stress\", \"strain_rate\" or \"fixed\" per axis, not '" + modes[a] + "'");
    if (b.mode[a] == 1 && !(b.stress[a] > 0))
      r.fail("stress", "a stress-controlled axis needs its target > 0 (Pa, compressive)");
    servo = servo || b.mode[a] == 1;
  }
  b.gain = r.number("gain", 0.5);
  if (!(b.gain > 0 && b.gain < 1))
    r.fail("gain", "must lie in (0, 1): the fraction of the force error removed per step");
  if (servo || r.has("max_speed")) {
    b.max_speed = r.number("max_speed");
    if (!(b.max_speed > 0)) r.fail("max_speed", "the servo walls' speed cap must be > 0 (m/s)");
  }
  if (r.has("shear_axis")) {
    b.shear_axis = r.integer("shear_axis", -1);
    if (b.shear_axis < 0 || b.shear_axis >= D) r.fail("shear_axis", "must be 0 .. dimension - 1");
    b.shear_rate = r.number("shear_strain_rate");
    if (!(b.shear_rate > 0)) r.fail("shear_strain_rate", "must be > 0 (1/s, compression)");
    const std::string lat = r.text("shear_lateral", "stress");
    if (lat == "fixed")
      b.lateral_held = true;
    else if (lat != "stress")
      r.fail("shear_lateral",
             "must be \"stress\" (the other axes keep their control) or \"fixed\" (held: "
             "one-dimensional compression)");
  }
  // its walls: planes on each face, normals inward
  for (int a = 0; a < D; ++a)
    for (int side = 0; side < 2; ++side) {
      GrainWallSpec w;
      w.name = name + "." + "xyz"[a] + (side ? "1" : "0");
      w.material = b.material;
      w.point = side ? b.max : b.min;
      w.normal.assign(D, 0.0);
      w.normal[a] = side ? -1.0 : 1.0;
      w.velocity.assign(D, 0.0);
      w.box_axis = a;
      w.box_side = side;
      c.dem.walls.push_back(w);
    }
}

void read_dem(Section& root, Case& c) {
  DemSpec& d = c.dem;
  d.active = !d.regions.empty();
  if (!d.active) {
    if (!d.walls.empty())
      root.fail("geometry", "plane walls are for grains, but the case has no grain region");
    if (root.has("contacts") || root.has("dem"))
      root.fail(root.has("dem") ? "dem" : "contacts", "the case has no grain region");
    return;
  }
  if (!c.fluids.empty() || !c.soils.empty() || !c.walls.empty())
    root.fail("materials",
              "grains together with SPH water, soil or wall particles are not supported yet "
              "(SPH-DEM coupling is a later issue): a case holds either grains or SPH particles");
  {
    Section ct = root.table("contacts");
    const auto names = ct.subtable_names();
    if (names.empty())
      ct.fail_section("is missing: grains need at least one contact law ([contacts.NAME])");
    for (const auto& name : names) {
      Section s = ct.table(name);
      ContactSpec k;
      k.name = name;
      if (s.has("between")) {
        k.between = s.texts("between");
        if (k.between.size() != 2) s.fail("between", "names two grain materials");
        for (const auto& b : k.between) {
          bool found = false;
          for (const auto& m : d.materials) found = found || m.name == b;
          if (!found) s.fail("between", "'" + b + "' is not a grain material");
        }
      }
      // A disk is a 1 m thick cylinder, not a sphere: Hertz's sphere law is the wrong one there,
      // so a 2D case states its choice.
      if (c.dimension == 2 && !s.has("normal"))
        s.fail("normal",
               "is required in 2D: \"linear\" (with kn) is the disk law; \"hertz\" "
               "applies the sphere law to 1 m thick disks");
      const std::string normal = s.text("normal", "hertz");
      if (normal == "hertz")
        k.normal = GrainNormal::Hertz;
      else if (normal == "linear")
        k.normal = GrainNormal::Linear;
      else
        s.fail("normal", "must be \"hertz\" or \"linear\"");
      const std::string tang =
          s.text("tangential", k.normal == GrainNormal::Hertz ? "mindlin" : "linear");
      if (tang == "mindlin")
        k.tangential = GrainTangential::Mindlin;
      else if (tang == "linear")
        k.tangential = GrainTangential::Linear;
      else if (tang == "none")
        k.tangential = GrainTangential::None;
      else
        s.fail("tangential", "must be \"mindlin\", \"linear\" or \"none\"");
      if (k.tangential == GrainTangential::Mindlin && k.normal != GrainNormal::Hertz)
        s.fail("tangential", "Mindlin's stiffness goes with normal = \"hertz\"");
      if (k.tangential == GrainTangential::Linear && k.normal != GrainNormal::Linear)
        s.fail(
            "tangential",
            "a linear tangential spring goes with normal = \"linear\" (Hertz takes \"mindlin\")");
      const std::string roll = s.text("rolling", "none");
      if (roll == "none")
        k.rolling = GrainRolling::None;
      else if (roll == "constant_torque")
        k.rolling = GrainRolling::ConstantTorque;
      else if (roll == "epsd")
        k.rolling = GrainRolling::Epsd;
      else
        s.fail("rolling", "must be \"none\", \"constant_torque\" (type A) or \"epsd\" (type C)");
      k.restitution = s.number("restitution", 0.5);
      if (!(k.restitution > 0 && k.restitution <= 1)) s.fail("restitution", "must lie in (0, 1]");
      k.friction = s.number("friction", 0.5);
      if (!(k.friction >= 0)) s.fail("friction", "must be >= 0");
      if (k.rolling != GrainRolling::None) {
        k.rolling_friction = s.number("rolling_friction");
        if (!(k.rolling_friction >= 0))
          s.fail("rolling_friction",
                 "must be >= 0 (dimensionless: the moment is capped at mu_r R* F_n)");
        if (k.rolling == GrainRolling::Epsd) {
          k.rolling_damping = s.number("rolling_damping", 0.3);
          if (!(k.rolling_damping >= 0)) s.fail("rolling_damping", "must be >= 0");
        }
      }
      if (k.normal == GrainNormal::Linear) {
        k.kn = s.number("kn");
        if (!(k.kn > 0)) s.fail("kn", "the normal stiffness must be > 0 (N/m)");
        k.kt_over_kn = s.number("kt_over_kn", 2.0 / 7.0);
        if (!(k.kt_over_kn >= 0)) s.fail("kt_over_kn", "must be >= 0");
      }
      k.clip = s.boolean("no_attraction", false);
      if (s.has("preparation_friction")) {
        k.preparation_friction = s.number("preparation_friction");
        if (!(k.preparation_friction >= 0)) s.fail("preparation_friction", "must be >= 0");
      }
      d.contacts.push_back(k);
      s.finish();
    }
    ct.finish();
    // every pair of materials a contact can meet has exactly one law
    int defaults = 0;
    for (const auto& k : d.contacts) defaults += k.between.empty();
    if (defaults > 1) ct.fail_section("has more than one law without `between` (the default)");
    for (std::size_t p = 0; p < d.materials.size(); ++p)
      for (std::size_t q = p; q < d.materials.size(); ++q) {
        int named = 0;
        for (const auto& k : d.contacts)
          if (k.between.size() == 2 &&
              ((k.between[0] == d.materials[p].name && k.between[1] == d.materials[q].name) ||
               (k.between[1] == d.materials[p].name && k.between[0] == d.materials[q].name)))
            ++named;
        if (named > 1)
          ct.fail_section("gives two laws between " + d.materials[p].name + " and " +
                          d.materials[q].name);
        if (named == 0 && defaults == 0 && !(d.materials[p].rigid && d.materials[q].rigid))
          ct.fail_section("has no law between " + d.materials[p].name + " and " +
                          d.materials[q].name +
                          " and no default (a [contacts.NAME] without `between`)");
      }
  }
  Section s = root.table("dem");
  d.dt = s.number("dt", 0.0);
  if (d.dt < 0) s.fail("dt", "must be >= 0 (0 = dt_factor x the Rayleigh time)");
  d.dt_factor = s.number("dt_factor", 0.2);
  if (!(d.dt_factor > 0 && d.dt_factor <= 1)) s.fail("dt_factor", "must lie in (0, 1]");
  d.skin = s.number("skin", 0.0);
  if (d.skin < 0) s.fail("skin", "must be >= 0 (m; 0 = 0.1 x the largest diameter)");
  d.contact_slots = s.integer("contact_slots", 24);
  if (d.contact_slots < 1 || d.contact_slots > 256) s.fail("contact_slots", "must lie in [1, 256]");
  d.local_damping = s.number("local_damping", 0.0);
  if (!(d.local_damping >= 0 && d.local_damping < 1))
    s.fail("local_damping", "must lie in [0, 1) (0 = off)");
  bool prep = d.box.shear_axis >= 0;
  for (const auto& k : d.contacts) prep = prep || k.preparation_friction >= 0;
  if (prep || s.has("preparation_end")) {
    d.preparation_end = s.number("preparation_end");
    if (!(d.preparation_end > 0))
      s.fail("preparation_end",
             "must be > 0 (s): when the preparation friction gives way and the shear starts");
  }
  s.finish();
}

bool read_grain_probe(Section& p, const std::string& type, const Case& c, ProbeSpec& s) {
  if (type == "rotational_energy")
    s.type = ProbeType::RotationalEnergy;
  else if (type == "contacts")
    s.type = ProbeType::Contacts;
  else if (type == "wall_contacts")
    s.type = ProbeType::WallContacts;
  else if (type == "coordination")
    s.type = ProbeType::Coordination;
  else if (type == "unbalanced_force")
    s.type = ProbeType::UnbalancedForce;
  else if (type == "wall_stress")
    s.type = ProbeType::WallStress;
  else if (type == "box_length")
    s.type = ProbeType::BoxLength;
  else if (type == "love_weber_stress")
    s.type = ProbeType::LoveWeber;
  else if (type == "fabric")
    s.type = ProbeType::Fabric;
  else if (type == "porosity")
    s.type = ProbeType::Porosity;
  else
    return false;
  if (!c.dem.active) p.fail("type", "'" + type + "' probes grains, and the case has none");
  if (s.type == ProbeType::Coordination) s.rattlers = p.boolean("rattlers", true);
  const bool box = s.type == ProbeType::WallStress || s.type == ProbeType::BoxLength ||
                   s.type == ProbeType::LoveWeber || s.type == ProbeType::Porosity;
  if (box && !c.dem.box.active)
    p.fail("type",
           "'" + type +
               "' reads the box specimen ([geometry] type = \"box_walls\"), and the case has none");
  if (s.type == ProbeType::WallStress || s.type == ProbeType::BoxLength) {
    s.axis = p.integer("axis", 0);
    if (s.axis < 0 || s.axis >= c.dimension) p.fail("axis", "must be 0 .. dimension - 1");
  }
  if (s.type == ProbeType::WallStress) {
    s.side = p.integer("side", 1);
    if (s.side != 0 && s.side != 1) p.fail("side", "must be 0 (the low wall) or 1 (the high wall)");
  }
  if (s.type == ProbeType::LoveWeber || s.type == ProbeType::Fabric) {
    s.component = read_tensor_component(p);
  }
  return true;
}

}  // namespace geosph
