// Outputs and restart: a run killed with SIGKILL and restarted from its last checkpoint ends in
// the same state, bit for bit, as a run that was never interrupted.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "case/reader.hpp"
#include "integrator/pass_timers.hpp"
#include "integrator/simulation.hpp"
#include "io/hdf5.hpp"
#include "io/summary.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

const std::string tg_case = std::string(GHOSTFSI_SOURCE_DIR) + "/cases/taylor_green.toml";

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  return pid;
}

int run_to_end(const std::vector<std::string>& args) {
  int status = 0;
  waitpid(spawn(args), &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> tg_run(const fs::path& out, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> a{GHOSTFSI_EXE, "run",
                             tg_case,      "--out",
                             out.string(), "--quiet",
                             "--threads",  "2",
                             "--set",      "fluid.dx=0.0166666666666666667",
                             "--set",      "time.t_end=0.6",
                             "--set",      "output.checkpoint_every=0.05",
                             "--set",      "output.fields_every=0.1"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("ghostfsi_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

// Runs `args` to the end in `ref`; runs it again in `killed`, SIGKILLs it once its second
// checkpoint exists, restarts it from there, and compares the final checkpoints.
void expect_restart_bit_for_bit(
    const std::string& name, const std::function<std::vector<std::string>(const fs::path&)>& args,
    const std::vector<std::string>& datasets) {
  const fs::path ref = fresh_dir(name + "_ref");
  const fs::path killed = fresh_dir(name + "_killed");
  ASSERT_EQ(run_to_end(args(ref)), 0);

  const pid_t pid = spawn(args(killed));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  fs::file_time_type first{};
  bool seen_second = false;
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    const auto t = fs::last_write_time(killed / "checkpoint.h5", ec);
    if (!ec) {
      if (first == fs::file_time_type{}) {
        first = t;
      } else if (t != first) {
        seen_second = true;
        break;
      }
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(seen_second);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed; make it longer";
  // Nothing already written is lost: the summary is absent, the fields index is readable.
  EXPECT_FALSE(fs::exists(killed / "summary.json"));
  { ghostfsi::io::H5File idx((killed / "fields.h5").string(), ghostfsi::io::H5File::Mode::read); }

  auto restart = args(killed);
  restart.insert(restart.end(), {"--restart", killed.string()});
  ASSERT_EQ(run_to_end(restart), 0);

  ghostfsi::io::H5File a((ref / "checkpoint.h5").string(), ghostfsi::io::H5File::Mode::read);
  ghostfsi::io::H5File b((killed / "checkpoint.h5").string(), ghostfsi::io::H5File::Mode::read);
  EXPECT_EQ(a.read_attribute_int("step"), b.read_attribute_int("step"));
  EXPECT_EQ(a.read_attribute_double("t"), b.read_attribute_double("t"));
  for (const auto& f : datasets) EXPECT_EQ(a.read_doubles(f), b.read_doubles(f)) << f;
  EXPECT_EQ(slurp(ref / "probes.csv"), slurp(killed / "probes.csv"));
  EXPECT_EQ(a.read_doubles("frame_times"), b.read_doubles("frame_times"));
  fs::remove_all(ref);
  fs::remove_all(killed);
}

TEST(Restart, KilledFluidRunRestartsBitForBit) {
  expect_restart_bit_for_bit("tg", [](const fs::path& out) { return tg_run(out); },
                             {"x", "y", "vx", "vy", "rho", "p", "ax", "ay", "drho", "m"});
}

TEST(Restart, KilledStructureRunRestartsBitForBit) {
  const std::string csm3 = std::string(GHOSTFSI_SOURCE_DIR) + "/cases/turek_hron_csm3.toml";
  expect_restart_bit_for_bit("csm3",
                             [&](const fs::path& out) {
                               return std::vector<std::string>{
                                   GHOSTFSI_EXE, "run",
                                   csm3,         "--out",
                                   out.string(), "--quiet",
                                   "--set",      "time.t_end=1.5",
                                   "--set",      "output.checkpoint_every=0.1",
                                   "--set",      "output.fields_every=0.5"};
                             },
                             {"structure_state"});
}

TEST(Outputs, RunWritesFieldsProbesSummary) {
  const fs::path out = fresh_dir("outputs");
  ASSERT_EQ(
      run_to_end({GHOSTFSI_EXE, "run", tg_case, "--out", out.string(), "--quiet", "--set",
                  "fluid.dx=0.05", "--set", "time.t_end=0.2", "--set", "output.fields_every=0.1"}),
      0);
  const std::string summary = slurp(out / "summary.json");
  for (const char* key : {"\"case\": \"taylor_green\"", "\"status\": \"ok\"",
                          "\"steps\":", "\"t_end\": 0.2", "\"wall_seconds\":", "\"n_fluid\": 400",
                          "\"n_nodes\":", "\"n_segments\":", "\"threads\":", "\"ranks\": 1",
                          "\"velocity_l2_error\":", "\"kinetic_energy_error\":"}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key << "\n" << summary;
  }
  // 400 particles of rho dx^2: the Taylor-Green pressure's cosines sum to zero over the periodic
  // lattice and the state equation is linear, so the mass is N rho0 dx^2 (rho0 = 1 kg/m^3 in the
  // case) = 1 kg/m to round-off; summary.json prints 10 significant digits.
  const auto at = summary.find("\"fluid_mass\": ");
  ASSERT_NE(at, std::string::npos) << summary;
  EXPECT_NEAR(std::stod(summary.substr(at + 14)), 400 * 1.0 * 0.05 * 0.05, 1e-9);
  ghostfsi::io::H5File idx((out / "fields.h5").string(), ghostfsi::io::H5File::Mode::read);
  const auto times = idx.read_doubles("time");
  ASSERT_EQ(times.size(), 3U);  // t = 0, 0.1, 0.2
  EXPECT_EQ(times.front(), 0.0);
  EXPECT_DOUBLE_EQ(times.back(), 0.2);
  // The index links each frame; reading through the link gives the particle arrays.
  EXPECT_EQ(idx.read_doubles("frame_000002/p").size(), 400U);
  EXPECT_EQ(idx.dims("frame_000002/xy"), (std::vector<std::size_t>{400, 2}));
  const std::string xmf = slurp(out / "fields.xmf");
  EXPECT_NE(xmf.find("fields/frame_000002.h5:/xy"), std::string::npos);
  const std::string probes = slurp(out / "probes.csv");
  EXPECT_EQ(probes.substr(0, probes.find('\n')),
            "t,step,kinetic_energy,momentum_x,momentum_y,quarter.vx,quarter.vy,quarter.p");
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().extension() == ".tmp", false) << "left a temporary file: " << e.path();
  }
  fs::remove_all(out);
}

// seconds_<pass> for every pass: each non-negative, the fluid pass above zero, together no more
// than the run's wall time; the rate is particles x steps over the passes' time.
TEST(Outputs, SummaryHasTheTimeOfEachPass) {
  const fs::path out = fresh_dir("pass_times");
  ghostfsi::Simulation sim(ghostfsi::load_case_file(
      tg_case, {"fluid.dx=0.05", "time.t_end=0.2", "output.fields_every=0.1"}));
  const ghostfsi::io::Summary s = sim.run({out, std::nullopt, false});
  auto get = [&](const std::string& key) {
    const auto* v = s.find(key);
    EXPECT_NE(v, nullptr) << key;
    return v ? std::get<double>(*v) : -1.0;
  };
  double total = 0.0;
  for (const char* pass : ghostfsi::PassTimers::names) {
    const double t = get(std::string("seconds_") + pass);
    EXPECT_GE(t, 0.0) << pass;
    total += t;
  }
  EXPECT_GT(get("seconds_fluid_pass"), 0.0);
  EXPECT_LE(total, get("wall_seconds"));
  const double steps = static_cast<double>(std::get<std::int64_t>(*s.find("steps")));
  EXPECT_NEAR(get("particle_steps_per_second"), 400.0 * steps / (total - get("seconds_output")),
              1e-9 * get("particle_steps_per_second"));
  fs::remove_all(out);
}

TEST(Outputs, CaseErrorExitsWithCodeTwoAndTouchesNothing) {
  const fs::path out = fresh_dir("bad");
  EXPECT_EQ(run_to_end({GHOSTFSI_EXE, "run", tg_case, "--out", out.string(), "--quiet", "--set",
                        "fluid.rho0=-1"}),
            2);
  EXPECT_FALSE(fs::exists(out));
}

// A restart into a new folder brings the frames before the checkpoint with it: every frame its
// fields.h5 lists opens, the old ones included.
TEST(Outputs, RestartIntoAnotherFolderKeepsEveryFrameReadable) {
  const fs::path first = fresh_dir("adopt_first");
  const fs::path second = fresh_dir("adopt_second");
  ASSERT_EQ(run_to_end(tg_run(first, {"--set", "time.t_end=0.2"})), 0);
  ASSERT_EQ(run_to_end(tg_run(second, {"--set", "time.t_end=0.3", "--restart", first.string()})),
            0);
  ghostfsi::io::H5File idx((second / "fields.h5").string(), ghostfsi::io::H5File::Mode::read);
  const auto times = idx.read_doubles("time");
  ASSERT_EQ(times.size(), 4U);  // t = 0, 0.1, 0.2 from the first run, 0.3 from the second
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string frame = "frame_00000" + std::to_string(k) + "/p";
    EXPECT_EQ(idx.read_doubles(frame).size(), 3600U) << frame;  // 60 x 60 at dx = 1/60
  }
  fs::remove_all(first);
  fs::remove_all(second);
}

TEST(Outputs, RestartWithoutCheckpointIsAClearError) {
  const fs::path out = fresh_dir("nockpt");
  fs::create_directories(out);
  EXPECT_EQ(run_to_end({GHOSTFSI_EXE, "run", tg_case, "--out", out.string(), "--quiet", "--restart",
                        out.string()}),
            2);
  fs::remove_all(out);
}

}  // namespace
