#include "case/case.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "case/expression.hpp"
#include "case/section.hpp"
#include "util/error.hpp"

namespace geosph {
namespace {

// Applies one "a.b.c=value" override to the parsed document. The value is read as TOML
// (numbers, booleans, arrays, quoted strings); anything else is taken as a bare string.
void apply_override(toml::table& doc, const std::string& assignment, std::set<std::string>& from_cli) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected KEY=VALUE, e.g. --set time.end=0.5");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("v", text);  // a bare word: take it as a string
  }
  toml::node* value = parsed.get("v");
  toml::table* t = &doc;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw InputError("--set " + assignment + ": empty part in key '" + key + "'");
    if (dot == std::string::npos) {
      t->insert_or_assign(part, std::move(*value));
      break;
    }
    toml::node* next = t->get(part);
    if (!next) {
      t->insert(part, toml::table{});
      next = t->get(part);
    }
    if (!next->is_table())
      throw InputError("--set " + assignment + ": '" + key.substr(0, dot) + "' is not a table");
    t = next->as_table();
    start = dot + 1;
  }
  from_cli.insert(key);
}

void read_materials(Section& root, Case& c) {
  Section mats = root.table("materials");
  const std::vector<std::string> names = mats.subtable_names();
  std::vector<std::string> fluid_names;  // pass 1: walls may name any fluid
  for (const auto& name : names) {
    const std::string model = mats.peek_text(name, "model");
    if (model == "tait") fluid_names.push_back(name);
    else if (model != "wall") {
      Section m = mats.table(name);
      m.text("model");  // missing or not a string: says so
      m.fail("model", "unknown model '" + model + "' (known: tait, wall)");
    }
  }
  for (const auto& name : names) {
    Section m = mats.table(name);
    const std::string model = m.text("model");
    if (model == "tait") {
      FluidSpec f;
      f.name = name;
      f.density = m.number("density", 1000.0);
      if (!(f.density > 0)) m.fail("density", "must be > 0");
      f.c0 = m.number("c0", 0.0);
      if (f.c0 < 0) m.fail("c0", "must be >= 0 (0 = 10 x the expected maximum speed)");
      f.gamma = m.number("gamma", 7.0);
      if (!(f.gamma > 0)) m.fail("gamma", "must be > 0");
      c.fluids.push_back(f);
    } else if (model == "wall") {
      WallSpec w;
      w.name = name;
      const std::string slip = m.text("boundary", "no_slip");
      if (slip == "no_slip") w.no_slip = true;
      else if (slip == "free_slip") w.no_slip = false;
      else m.fail("boundary", "must be \"no_slip\" or \"free_slip\", not '" + slip + "'");
      const std::string fluid = m.text("fluid", fluid_names.empty() ? std::string() : fluid_names[0]);
      w.fluid = -1;
      for (std::size_t k = 0; k < fluid_names.size(); ++k)
        if (fluid_names[k] == fluid) w.fluid = int(k);
      if (w.fluid < 0) m.fail("fluid", "names no fluid material ('" + fluid + "')");
      c.walls.push_back(w);
    } else {
      m.fail("model", "unknown model '" + model + "' (known: tait, wall)");
    }
    m.finish();
  }
  mats.finish();
  if (c.fluids.empty()) mats.fail_section("needs at least one material with model = \"tait\"");
}

int material_index(Section& s, const Case& c, bool wall) {
  const std::string name = s.text("material");
  if (wall) {
    for (std::size_t k = 0; k < c.walls.size(); ++k)
      if (c.walls[k].name == name) return int(k);
  } else {
    for (std::size_t k = 0; k < c.fluids.size(); ++k)
      if (c.fluids[k].name == name) return int(k);
  }
  s.fail("material", "'" + name + "' is not a " + std::string(wall ? "wall" : "fluid") +
                         " material in [materials]");
}

void read_geometry(Section& root, Case& c) {
  Section g = root.table("geometry");
  for (const auto& name : g.scalar_names()) g.number(name);  // echo the named sizes
  for (const auto& name : g.subtable_names()) {
    Section r = g.table(name);
    RegionSpec s;
    s.name = name;
    s.type = r.text("type");
    const std::string kind = r.text("kind", s.type == "tank" ? "wall" : "fluid");
    if (kind != "fluid" && kind != "wall") r.fail("kind", "must be \"fluid\" or \"wall\"");
    s.is_wall = (kind == "wall");
    s.material = material_index(r, c, s.is_wall);
    if (s.type == "box" || s.type == "tank") {
      s.min = r.numbers("min", c.dimension);
      s.max = r.numbers("max", c.dimension);
      for (int a = 0; a < c.dimension; ++a)
        if (!(s.max[a] > s.min[a])) r.fail("max", "must exceed min on every axis");
      if (s.type == "tank") {
        if (!s.is_wall) r.fail("kind", "a tank is made of wall particles");
        s.open_top = r.boolean("open_top", true);
        s.layers = r.integer("layers", 0);
        if (s.layers < 0) r.fail("layers", "must be >= 0 (0 = fill the kernel support)");
      }
    } else if (s.type == "polygon") {
      if (c.dimension != 2) r.fail("type", "polygons are 2D only; use boxes in 3D");
      s.points = r.points("points");
      if (s.points.size() < 3) r.fail("points", "a polygon needs at least 3 points");
    } else {
      r.fail("type", "unknown region type '" + s.type + "' (known: box, polygon, tank)");
    }
    if (!s.is_wall) s.hydrostatic = r.boolean("hydrostatic", true);
    c.regions.push_back(s);
    r.finish();
  }
  g.finish();
  bool fluid = false;
  for (const auto& r : c.regions) fluid = fluid || !r.is_wall;
  if (!fluid) g.fail_section("defines no fluid region");
}

void read_probes(Section& root, Case& c) {
  if (!root.has("probes")) return;
  Section ps = root.table("probes");
  for (const auto& name : ps.subtable_names()) {
    Section p = ps.table(name);
    ProbeSpec s;
    s.name = name;
    const std::string type = p.text("type");
    if (type == "pressure") {
      s.type = ProbeType::Pressure;
      s.point = p.numbers("point", c.dimension);
    } else if (type == "surface") {
      s.type = ProbeType::Surface;
      s.x = p.number("x");
    } else if (type == "front") {
      s.type = ProbeType::Front;
    } else {
      p.fail("type", "unknown probe type '" + type + "' (known: pressure, surface, front)");
    }
    c.probes.push_back(s);
    p.finish();
  }
  ps.finish();
}

}  // namespace

Case load_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open case file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  toml::table doc;
  try {
    doc = toml::parse(buffer.str(), path);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << path << ":" << e.source().begin.line << ":" << e.source().begin.column
        << ": malformed TOML: " << e.description();
    throw InputError(msg.str());
  }
  CaseContext ctx;
  ctx.file = path;
  for (const auto& o : overrides) apply_override(doc, o, ctx.from_cli);

  Case c;
  c.file = path;
  Section root(&doc, "", &ctx, &c.resolved);
  c.dimension = root.integer("dimension", 2);
  if (c.dimension != 2 && c.dimension != 3) root.fail("dimension", "must be 2 or 3");
  // Named sizes in [geometry] are variables for every expression after them (dp included).
  if (root.has("geometry")) {
    Section g = root.table("geometry");
    for (const auto& name : g.scalar_names()) ctx.vars[name] = g.number(name);
  }
  c.dp = root.number("dp");
  if (!(c.dp > 0)) root.fail("dp", "the particle spacing must be > 0");
  ctx.vars["dp"] = c.dp;
  const int dim = c.dimension;
  {
    Section s = root.table("sph");
    const std::string k = s.text("kernel", "wendland");
    if (k != "wendland" && k != "cubic_spline")
      s.fail("kernel", "must be \"wendland\" or \"cubic_spline\", not '" + k + "'");
    c.kernel = k;
    c.h_over_dp = s.number("h_over_dp", 1.3);
    if (!(c.h_over_dp >= 0.8 && c.h_over_dp <= 3)) s.fail("h_over_dp", "must lie in [0.8, 3]");
    c.alpha = s.number("alpha", 0.1);
    c.beta = s.number("beta", 0.0);
    if (c.alpha < 0 || c.beta < 0) s.fail("alpha", "alpha and beta must be >= 0");
    c.diffusion = s.text("density_diffusion", "fourtakas");
    if (c.diffusion != "none" && c.diffusion != "molteni" && c.diffusion != "fourtakas")
      s.fail("density_diffusion", "must be \"none\", \"molteni\" or \"fourtakas\"");
    c.delta = s.number("delta", 0.1);
    if (c.delta < 0) s.fail("delta", "must be >= 0");
    c.cfl = s.number("cfl", 0.25);
    if (!(c.cfl > 0)) s.fail("cfl", "must be > 0");
    c.reorder_every = s.integer("reorder_every", 20);
    if (c.reorder_every < 0) s.fail("reorder_every", "must be >= 0 (0 = never)");
    s.finish();
  }
  std::vector<double> g0(dim, 0.0);
  g0[dim - 1] = -9.81;
  c.gravity = root.numbers("gravity", dim, g0);
  {
    Section t = root.table("time");
    c.t_end = t.number("end");
    if (!(c.t_end > 0)) t.fail("end", "must be > 0");
    c.output_every = t.number("output_every", c.t_end / 10);
    if (!(c.output_every > 0)) t.fail("output_every", "must be > 0");
    c.probe_every = t.number("probe_every", c.output_every / 10);
    if (!(c.probe_every > 0)) t.fail("probe_every", "must be > 0");
    c.dt_max = t.number("dt_max", 0.0);
    if (c.dt_max < 0) t.fail("dt_max", "must be >= 0 (0 = no cap)");
    t.finish();
  }
  {
    Section d = root.table("domain");
    c.domain_min = d.numbers("min", dim);
    c.domain_max = d.numbers("max", dim);
    for (int a = 0; a < dim; ++a)
      if (!(c.domain_max[a] > c.domain_min[a])) d.fail("max", "must exceed min on every axis");
    c.periodic = d.booleans("periodic", dim, std::vector<bool>(dim, false));
    d.finish();
  }
  read_materials(root, c);
  read_geometry(root, c);
  read_probes(root, c);
  root.finish();
  return c;
}

}  // namespace geosph
