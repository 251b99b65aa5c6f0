// Field output: one HDF5 file per output time under fields/, written atomically, an index
// fields.h5 that links them all (h5py and h5dump follow the links), and fields.xmf beside it
// for ParaView. A killed run loses at most the frame being written.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "fem/structure.hpp"
#include "sph/fluid_state.hpp"

namespace ghostfsi::io {

class FieldWriter {
 public:
  explicit FieldWriter(std::filesystem::path dir);
  // One output time: the fluid particles and, where there is one, the structure's nodes, quads,
  // displacement, velocity, nodal Cauchy stress and, where walls are, the wetted segments with
  // the fluid's force on each (N/m).
  void write(const sph::FluidState& s, const fem::Structure* structure, double t, std::int64_t step,
             const std::vector<double>* segment_fx = nullptr,
             const std::vector<double>* segment_fy = nullptr);
  // Frames written before a checkpoint, so a restart continues the same sequence.
  void resume(std::vector<double> times, std::vector<std::int64_t> steps,
              std::vector<std::int64_t> counts);
  // On a restart into another folder: the frames written before the checkpoint, taken from the
  // folder that wrote it (hard links where the file system allows, else copies), so that the
  // index links only files of this folder. Returns how many of them that folder no longer holds.
  [[nodiscard]] std::size_t adopt_frames(const std::filesystem::path& source_dir) const;
  // Deletes frame files numbered past the frames written so far: left by an earlier, longer run
  // into the same folder, or by the part of a run after the checkpoint it restarts from.
  void remove_frames_after_last() const;
  [[nodiscard]] const std::vector<double>& times() const { return times_; }
  [[nodiscard]] const std::vector<std::int64_t>& steps() const { return steps_; }
  [[nodiscard]] const std::vector<std::int64_t>& counts() const { return counts_; }

 private:
  void write_index() const;
  void write_xdmf() const;
  [[nodiscard]] std::string frame_name(std::size_t k) const;
  std::filesystem::path dir_;
  std::vector<double> times_;
  std::vector<std::int64_t> steps_;
  std::vector<std::int64_t> counts_;
  std::int64_t structure_nodes_ = 0, structure_quads_ = 0;
};

}  // namespace ghostfsi::io
