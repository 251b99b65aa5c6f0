#include "io/fields_writer.hpp"

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "io/hdf5.hpp"

namespace ghostfsi::io {

namespace fs = std::filesystem;

namespace {
void write_structure(H5File& f, const fem::Structure& st) {
  const std::size_t n = st.x().size();
  std::vector<double> xy(2 * n), ux(n), uy(n);
  for (std::size_t i = 0; i < n; ++i) {
    xy[2 * i] = st.x()[i];
    xy[2 * i + 1] = st.y()[i];
    ux[i] = st.x()[i] - st.x0()[i];
    uy[i] = st.y()[i] - st.y0()[i];
  }
  H5Gclose(H5Gcreate2(f.id(), "structure", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  f.write_matrix("structure/xy", xy, n, 2);
  f.write("structure/ux", ux);
  f.write("structure/uy", uy);
  f.write("structure/vx", st.vx());
  f.write("structure/vy", st.vy());
  std::vector<double> sxx, syy, sxy;
  st.nodal_cauchy_stress(sxx, syy, sxy);
  f.write("structure/sxx", sxx);
  f.write("structure/syy", syy);
  f.write("structure/sxy", sxy);
  std::vector<std::int64_t> quads;
  for (const auto& q : st.quads()) quads.insert(quads.end(), q.begin(), q.end());
  f.write("structure/quads", quads);
}

// structure/segments (node pairs a -> b, the body on the left), their body and the fluid's force.
void write_segments(H5File& f, const fem::Structure& st, const std::vector<double>& fx,
                    const std::vector<double>& fy) {
  const auto& segs = st.segments();
  if (segs.empty() || fx.size() != segs.size()) return;
  std::vector<std::int64_t> ab, body;
  for (const auto& sg : segs) {
    ab.insert(ab.end(), {sg.a, sg.b});
    body.push_back(sg.body);
  }
  f.write("structure/segments", ab);
  f.write("structure/segment_body", body);
  f.write("structure/segment_fx", fx);
  f.write("structure/segment_fy", fy);
}
}  // namespace

FieldWriter::FieldWriter(fs::path dir) : dir_(std::move(dir)) {
  fs::create_directories(dir_ / "fields");
}

std::string FieldWriter::frame_name(std::size_t k) const {
  return fmt::format("fields/frame_{:06d}.h5", k);
}

void FieldWriter::resume(std::vector<double> times, std::vector<std::int64_t> steps,
                         std::vector<std::int64_t> counts) {
  times_ = std::move(times);
  steps_ = std::move(steps);
  counts_ = std::move(counts);
}

void FieldWriter::write(const sph::FluidState& s, const fem::Structure* structure, double t,
                        std::int64_t step, const std::vector<double>* segment_fx,
                        const std::vector<double>* segment_fy) {
  const std::size_t k = times_.size();
  const std::size_t n = s.n_owned;
  commit_atomically(dir_ / frame_name(k), [&](const fs::path& tmp) {
    H5File f(tmp.string(), H5File::Mode::create);
    std::vector<double> xy(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
      xy[2 * i] = s.x[i];
      xy[2 * i + 1] = s.y[i];
    }
    f.write_matrix("xy", xy, n, 2);
    auto head = [n](const std::vector<double>& v) {
      return std::vector<double>(v.begin(), v.begin() + n);
    };
    f.write("vx", head(s.vx));
    f.write("vy", head(s.vy));
    f.write("rho", head(s.rho));
    f.write("p", head(s.p));
    f.write("id", std::vector<std::int64_t>(s.id.begin(), s.id.begin() + n));
    f.write("zone", s.zone_codes(n));  // 0 fluid, 1 inlet buffer, 2 outlet buffer
    f.write_attribute("time", t);
    f.write_attribute("step", static_cast<std::int64_t>(step));
    f.write_attribute("units", std::string("SI: m, m/s, kg/m^3, Pa"));
    if (structure != nullptr) write_structure(f, *structure);
    if (structure != nullptr && segment_fx != nullptr && segment_fy != nullptr) {
      write_segments(f, *structure, *segment_fx, *segment_fy);
    }
  });
  if (structure != nullptr) {
    structure_nodes_ = structure->num_nodes();
    structure_quads_ = static_cast<std::int64_t>(structure->quads().size());
  }
  times_.push_back(t);
  steps_.push_back(step);
  counts_.push_back(static_cast<std::int64_t>(n));
  write_index();
  write_xdmf();
}

std::size_t FieldWriter::adopt_frames(const fs::path& source_dir) const {
  std::error_code same_ec;
  if (fs::equivalent(source_dir, dir_, same_ec)) return 0;
  std::size_t missing = 0;
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const fs::path from = source_dir / frame_name(k);
    const fs::path to = dir_ / frame_name(k);
    if (!fs::exists(from)) {
      ++missing;
      continue;
    }
    fs::remove(to);
    std::error_code link_ec;
    fs::create_hard_link(from, to, link_ec);
    if (link_ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  }
  return missing;
}

void FieldWriter::remove_frames_after_last() const {
  for (std::size_t k = times_.size();; ++k) {
    const fs::path f = dir_ / frame_name(k);
    if (!fs::exists(f)) break;  // frames are numbered without gaps
    fs::remove(f);
  }
}

void FieldWriter::write_index() const {
  commit_atomically(dir_ / "fields.h5", [&](const fs::path& tmp) {
    H5File f(tmp.string(), H5File::Mode::create);
    f.write("time", times_);
    f.write("step", steps_);
    for (std::size_t k = 0; k < times_.size(); ++k) {
      f.external_link(fmt::format("frame_{:06d}", k), frame_name(k), "/");
    }
  });
}

void FieldWriter::write_xdmf() const {
  std::string x =
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      "  <Grid Name=\"fluid\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const std::string file = frame_name(k);
    const auto n = counts_[k];
    x += fmt::format(
        "   <Grid Name=\"fluid_{0}\" GridType=\"Uniform\">\n"
        "    <Time Value=\"{1:.17g}\"/>\n"
        "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{2}\"/>\n"
        "    <Geometry GeometryType=\"XY\">\n"
        "     <DataItem Dimensions=\"{2} 2\" NumberType=\"Float\" Precision=\"8\" "
        "Format=\"HDF\">{3}:/xy</DataItem>\n    </Geometry>\n",
        k, times_[k], n, file);
    for (const char* name : {"vx", "vy", "rho", "p"}) {
      x += fmt::format(
          "    <Attribute Name=\"{0}\" Center=\"Node\">\n"
          "     <DataItem Dimensions=\"{1}\" NumberType=\"Float\" Precision=\"8\" "
          "Format=\"HDF\">{2}:/{0}</DataItem>\n    </Attribute>\n",
          name, n, file);
    }
    x += fmt::format(
        "    <Attribute Name=\"id\" Center=\"Node\">\n"
        "     <DataItem Dimensions=\"{0}\" NumberType=\"Int\" Precision=\"8\" "
        "Format=\"HDF\">{1}:/id</DataItem>\n    </Attribute>\n   </Grid>\n",
        n, file);
  }
  x += "  </Grid>\n";
  if (structure_nodes_ > 0) {
    x += "  <Grid Name=\"structure\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < times_.size(); ++k) {
      const std::string file = frame_name(k);
      x += fmt::format(
          "   <Grid Name=\"structure_{0}\" GridType=\"Uniform\">\n"
          "    <Time Value=\"{1:.17g}\"/>\n"
          "    <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"{2}\">\n"
          "     <DataItem Dimensions=\"{2} 4\" NumberType=\"Int\" Precision=\"8\" "
          "Format=\"HDF\">{4}:/structure/quads</DataItem>\n    </Topology>\n"
          "    <Geometry GeometryType=\"XY\">\n"
          "     <DataItem Dimensions=\"{3} 2\" NumberType=\"Float\" Precision=\"8\" "
          "Format=\"HDF\">{4}:/structure/xy</DataItem>\n    </Geometry>\n",
          k, times_[k], structure_quads_, structure_nodes_, file);
      for (const char* name : {"ux", "uy", "vx", "vy", "sxx", "syy", "sxy"}) {
        x += fmt::format(
            "    <Attribute Name=\"{0}\" Center=\"Node\">\n"
            "     <DataItem Dimensions=\"{1}\" NumberType=\"Float\" Precision=\"8\" "
            "Format=\"HDF\">{2}:/structure/{0}</DataItem>\n    </Attribute>\n",
            name, structure_nodes_, file);
      }
      x += "   </Grid>\n";
    }
    x += "  </Grid>\n";
  }
  x += " </Domain>\n</Xdmf>\n";
  write_text_atomically(dir_ / "fields.xmf", x);
}

}  // namespace ghostfsi::io
