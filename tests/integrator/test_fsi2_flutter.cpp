// FSI2 at dx = 0.01 in its periodic flutter. Running from t = 0 to the developed oscillation
// took about 2 300 s on one thread, so the test restarts from the state at t = 15 s of a full run
// (tests/data/fsi2_dx001_t15/checkpoint.h5, written by `ghostfsi run
// cases/turek_hron_fsi2.toml --set fluid.dx=0.01`; the regeneration command is in
// tests/data/README.md) and runs 1.2 s more, over two periods of the bar. Its tip amplitude and
// frequency are measured over the new samples only.
//
// The bounds are half of what halving dx did in the full runs with the wall's acceleration
// (summary.json, last two periods; README, "Turek–Hron"): from dx = 0.01 (20 Dec) to 0.005
// (20 Dec, to t = 15 s) the amplitude rose from 78.1 to 84.7 mm (+8.5 %) and the frequency from
// 1.827 to 1.886 Hz (+3.2 %). So a change that moves the coarse flutter by more than 4.2 % in
// amplitude or 1.6 % in frequency fails. The centres are those of the run that wrote the
// fixture: its summary.json amplitude, 78.1 mm (it still grows by about 1 mm/s), and the mean
// frequency of its 1.2 s windows starting every 0.1 s from t = 11.5 to 13.8 s, measured as
// below, 1.820 Hz with a standard deviation of 0.0097 Hz. That is the flutter's own
// cycle-to-cycle scatter: its 3 sigma, 1.6 %, is the frequency bound too, so the bound is as
// tight as the flutter lets a 1.2 s window be. This window itself measured 75.5 mm and
// 1.839 Hz.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "integrator/simulation.hpp"

namespace ghostfsi {
namespace {

namespace fs = std::filesystem;

struct Series {
  std::vector<double> t, uy;
};

// Columns t and A.uy of probes.csv, for t > t_from.
Series read_tip(const fs::path& csv, double t_from) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) head.push_back(c);
  }
  const auto col = [&](const std::string& name) {
    for (std::size_t k = 0; k < head.size(); ++k) {
      if (head[k] == name) return k;
    }
    ADD_FAILURE() << "no column " << name << " in " << csv;
    return std::size_t{0};
  };
  const std::size_t ct = col("t"), cu = col("A.uy");
  Series s;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) v.push_back(std::stod(c));
    if (v[ct] > t_from) {
      s.t.push_back(v[ct]);
      s.uy.push_back(v[cu]);
    }
  }
  return s;
}

TEST(TurekHronFsi2, CoarseFlutterKeepsItsAmplitudeAndFrequency) {
  const fs::path src(GHOSTFSI_SOURCE_DIR);
  const fs::path out = fs::temp_directory_path() / "ghostfsi_test_fsi2_flutter";
  fs::remove_all(out);
  const double t0 = 15.0, t1 = 16.2;
  Simulation sim(load_case_file((src / "cases/turek_hron_fsi2.toml").string(),
                                {"fluid.dx=0.01", "time.t_end=" + std::to_string(t1),
                                 "output.fields_every=0", "output.checkpoint_every=0"}));
  RunOptions opt;
  opt.out_dir = out;
  opt.restart_dir = src / "tests/data/fsi2_dx001_t15";
  opt.progress = false;
  (void)sim.run(opt);
  const Series s = read_tip(out / "probes.csv", t0);
  ASSERT_GT(s.t.size(), 100u);

  // Crossings of the window's mean either way, by linear interpolation. That mean is not the
  // mean of whole periods, so up and down half periods differ; each period is measured between
  // crossings of the same direction (k, k + 2). Amplitude: half the range.
  double mean = 0.0, lo = s.uy[0], hi = s.uy[0];
  for (const double u : s.uy) {
    mean += u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  mean /= static_cast<double>(s.uy.size());
  std::vector<double> cross;
  for (std::size_t k = 0; k + 1 < s.t.size(); ++k) {
    const double a = s.uy[k] - mean, b = s.uy[k + 1] - mean;
    if ((a < 0.0) != (b < 0.0)) cross.push_back(s.t[k] - a * (s.t[k + 1] - s.t[k]) / (b - a));
  }
  ASSERT_GE(cross.size(), 4u) << "the bar no longer oscillates";
  double period = 0.0;
  for (std::size_t k = 0; k + 2 < cross.size(); ++k) period += cross[k + 2] - cross[k];
  const double f = static_cast<double>(cross.size() - 2) / period;
  const double amplitude = 0.5 * (hi - lo);
  EXPECT_NEAR(amplitude, 78.1e-3, 0.042 * 78.1e-3);
  EXPECT_NEAR(f, 1.820, 0.016 * 1.820);
}

}  // namespace
}  // namespace ghostfsi
