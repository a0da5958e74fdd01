// One memory budget per run (issue 29): every allocation that grows with the input or an option is estimated
// first and refused with one line naming the file or the option, exit 2, before it passes the budget. Each case
// is made small by a small --memory-budget, so the test stays fast and light; each child's peak resident memory
// (wait4's rusage) shows the refusal came before the allocation. Before the fix each of them loaded or rendered
// (or, at the default budget, ran out of memory), and --memory-budget did not exist.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "badinput/bad_input_support.h"
#include "common/scene/load/json_memory.h"
#include "common/scene/load/obj_memory.h"
#include "common/scene/load/scene_loader.h"
#include "common/util/errors.h"
#include "common/util/memory_budget.h"
#include "common/util/sandboxed_child.h"  // RASTRAY_ASAN
#include "renderers/renderers.h"

using namespace std::string_literals;

namespace rastray::test {
namespace {

struct PeakRun {
  CommandResult result;
  long peak_kib = 0;  // the child's peak resident set (ru_maxrss)
};

// The CLI in a child of its own, whose own peak resident memory wait4 reports.
// Under AddressSanitizer freed blocks wait in a quarantine (256 MiB by default) instead of being reused, so the scan's
// many small freed blocks would count as resident; the child runs without it to measure what the program holds.
PeakRun run_cli_measured(const std::string& args, const std::filesystem::path& dir) {
#if defined(RASTRAY_ASAN)
  const std::string env = "ASAN_OPTIONS=\"${ASAN_OPTIONS}:quarantine_size_mb=0\" ";
#else
  const std::string env;
#endif
  const std::string cmd = env + "exec \"" + std::string(RASTRAY_CLI) + "\" " + args + " >" + quote(dir / "run.out") +
                          " 2>" + quote(dir / "run.err") + " </dev/null";
  PeakRun run;
  pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  if (pid < 0 || ::wait4(pid, &status, 0, &usage) != pid) return run;
  run.result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.result.out = read_bytes(dir / "run.out");
  run.result.err = read_bytes(dir / "run.err");
  run.peak_kib = usage.ru_maxrss;
  return run;
}

// The program's own peak on one triangle (its libraries, its start-up: about 15 MiB, more under a sanitizer),
// measured once in a folder of its own beside the test's.
long program_peak_kib() {
  static const long peak = [] {
    const std::filesystem::path dir =
        std::filesystem::path(RASTRAY_BINARY_DIR) / "test_output" / "MemoryBudget.program";
    std::filesystem::create_directories(dir);
    write_bytes(dir / "t.obj", triangle_obj());
    return run_cli_measured("render " + quote(dir / "t.obj") + " --size 16x12 --out " + quote(dir / "t.png"), dir)
        .peak_kib;
  }();
  return peak;
}

// Refused with one line naming `fragments`, and the child's peak within half of `budget_mib` of the program's own:
// the estimate came first (the refused allocation would have taken the budget and more).
void expect_refused_early(const PeakRun& run, std::initializer_list<std::string> fragments, long budget_mib) {
  expect_bad_input(run.result, fragments);
  EXPECT_NE(run.result.err.find("over the memory budget"), std::string::npos) << run.result.err;
  const long program = program_peak_kib();
  EXPECT_LT(run.peak_kib, program + budget_mib * 1024 / 2)
      << "peak " << run.peak_kib << " KiB (the program alone " << program << ") for: " << run.result.err;
}

TEST(MemoryBudget, SizesAsTheOptionTakesThem) {
  EXPECT_EQ(parse_memory_budget("4G").bytes(), 4ull << 30);
  EXPECT_EQ(parse_memory_budget("512M").bytes(), 512ull << 20);
  EXPECT_EQ(parse_memory_budget("512MiB").bytes(), 512ull << 20);
  EXPECT_EQ(parse_memory_budget("1.5g").bytes(), 3ull << 29);
  EXPECT_EQ(parse_memory_budget("2T").bytes(), 2ull << 40);
  EXPECT_EQ(parse_memory_budget("1048576").bytes(), 1ull << 20);
  EXPECT_FALSE(parse_memory_budget("none").limited());
  for (const char* bad : {"0", "1K", "-4G", "4X", "nan", "inf", "0x10G", "G", "4..5G", "", "1e9", "2048T"})
    EXPECT_NE(memory_budget_problem(bad), "") << bad;
  EXPECT_THROW(parse_memory_budget("0"), InputError);
}

TEST(MemoryBudget, TheMachinesDefaultIsThreeQuartersOfItsMemoryAtMost) {
  const MemoryBudget b = MemoryBudget::of_this_machine();
  const uint64_t physical = uint64_t(::sysconf(_SC_PHYS_PAGES)) * uint64_t(::sysconf(_SC_PAGE_SIZE));
  ASSERT_TRUE(b.limited());
  EXPECT_LE(b.bytes(), physical / 4 * 3);
  EXPECT_GE(b.bytes(), kMinMemoryBudget);
}

TEST(MemoryBudget, TheMessageSaysWhoNeedsHowMuchAgainstWhichBudget) {
  const MemoryBudget b = MemoryBudget::of(64ull << 20);
  EXPECT_NO_THROW(b.check(60ull << 20, "x", "of y"));
  try {
    b.check(48ull << 20, "--shadow-map-size 8192 with 8 lights", "of shadow maps", 32ull << 20);
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--shadow-map-size 8192 with 8 lights needs about 48.0 MiB of shadow maps (80.0 MiB with the "
                 "32.0 MiB the run holds already), over the memory budget of 64.0 MiB (--memory-budget)");
  }
  // What callers hold counts in every check below them; without a budget nothing is refused.
  EXPECT_THROW(b.holding(40ull << 20).check(30ull << 20, "x", "of y"), InputError);
  EXPECT_NO_THROW(MemoryBudget().check(~0ull, "x", "of y"));
  EXPECT_EQ(b.left(16ull << 20), 48ull << 20);
}

TEST(MemoryBudget, AnObjOfSmallFacesIsRefusedBeforeTinyobjloaderParsesIt) {
  // 4 MB of `f 1 2 3`: about 25 times its size to load, so 64 MiB are not enough (80 MB would take 1.95 GB).
  auto dir = temp_dir();
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int i = 0; i < 500000; ++i) obj += "f 1 2 3\n";
  write_bytes(dir / "m.obj", obj);
  PeakRun run = run_cli_measured("check " + quote(dir / "m.obj") + " --memory-budget 64M", dir);
  expect_refused_early(run, {"m.obj needs about", "to load (3 vertices, 500000 faces)", "64.0 MiB"}, 64);
  // The same file within a budget it fits: loaded and checked as before (exit 1: its faces are copies of one).
  EXPECT_EQ(run_cli_measured("check " + quote(dir / "m.obj") + " --memory-budget 1G", dir).result.exit_code, 1);
}

TEST(MemoryBudget, TheObjEstimateIsAnUpperBoundThatIsNotFarOff) {
  // The counts of 2.5 million `f 1 2 3` faces (20 MB): measured at 490 MB peak (docs/robustness.md).
  ObjCounts c;
  c.bytes = 20000024, c.positions = 3, c.faces = 2500000, c.corners = 7500000, c.plain_corners = 7500000;
  const double estimate = double(obj_load_bytes(c));
  EXPECT_GT(estimate, 490e6);
  EXPECT_LT(estimate, 2 * 490e6);
}

TEST(MemoryBudget, AJsonDocumentIsCountedBeforeItIsParsed) {
  // 4 MB of inline positions: a DOM of about 30 times its text, refused before nlohmann parses it.
  auto dir = temp_dir();
  std::string positions;
  for (int i = 0; i < 500000; ++i) positions += (i ? ",[0,0,0]" : "[0,0,0]");
  write_bytes(dir / "s.json", R"({"meshes": [{"positions": [)" + positions + R"(], "triangles": [[0, 1, 2]]}]})");
  PeakRun run = run_cli_measured(
      "render " + quote(dir / "s.json") + " --out " + quote(dir / "o.png") + " --memory-budget 64M", dir);
  expect_refused_early(run, {"s.json needs about", "to parse (", "JSON values)"}, 64);
  EXPECT_FALSE(std::filesystem::exists(dir / "o.png"));
  // Counted outside strings only.
  JsonCounts c = count_json(R"({"a": [[0,0,0],[1,1,1]], "b": "x,[{:"})");
  EXPECT_EQ(c.arrays, 3u);
  EXPECT_EQ(c.objects, 1u);
  EXPECT_EQ(c.members, 2u);
  EXPECT_EQ(c.strings, 3u);
  EXPECT_EQ(c.string_bytes, 7u);  // "a", "b" and the string's 5 bytes, whose brackets are not counted
}

TEST(MemoryBudget, ShadowMapsOfEightLightsAt8192AreRefusedNamingTheOption) {
  // 8 lights x 6 faces x 8192^2 texels x 4 bytes = 12.0 GiB if every face kept its texels; the faces that see the
  // quad and the sphere keep 3.5 GiB (measured: 3.5 GiB peak when it runs), over a 2 GiB budget.
  auto dir = temp_dir();
  std::string lights;
  for (int l = 0; l < 8; ++l)
    lights += std::string(l ? "," : "") + R"({"position": [)" + std::to_string(l) + ", 3, 1]}";
  write_bytes(dir / "s.json", R"({"meshes": [{"shape": "quad", "corner": [-1, 0, -1], "u": [0, 0, 2], "v": [2, 0, 0]}],
    "spheres": [{"center": [0, 0.5, 0], "radius": 0.5}], "camera": {"eye": [0, 2, 4], "target": [0, 0, 0]},
    "lights": [)" + lights + "]}");
  PeakRun run = run_cli_measured("render " + quote(dir / "s.json") + " --renderer raster --size 64x48 --out " +
                                     quote(dir / "o.png") + " --shadow-map-size 8192 --memory-budget 2G",
                                 dir);
  expect_refused_early(run, {"--shadow-map-size 8192 with 8 lights needs about 3.5 GiB of shadow maps", "2.0 GiB"},
                       2048);
  EXPECT_FALSE(std::filesystem::exists(dir / "o.png"));
  // Mesa's (when this build has it) keep every face, 12 GiB, and are refused by the same rule.
  PeakRun gl = run_cli_measured("render " + quote(dir / "s.json") + " --renderer gl --size 64x48 --out " +
                                    quote(dir / "o.png") + " --shadow-map-size 8192 --memory-budget 2G",
                                dir);
  if (gl.result.err.find("has no OSMesa") == std::string::npos)
    expect_refused_early(gl, {"--shadow-map-size 8192 with 8 lights needs about 12.", "of shadow maps"}, 2048);
}

TEST(MemoryBudget, TenToriAtTessellation4096AreRefusedNamingTheOption) {
  // 10 x 2 x 4096 x 2086 triangles = 171 million: about 34 GiB to draw.
  auto dir = temp_dir();
  std::string tori;
  for (int t = 0; t < 10; ++t)
    tori += std::string(t ? "," : "") + R"({"center": [)" + std::to_string(3 * t) +
            R"(, 0, 0], "major_radius": 1, "minor_radius": 0.35})";
  write_bytes(dir / "s.json", R"({"tori": [)" + tori + R"(], "camera": {"eye": [13, 5, 20], "target": [13, 0, 0]},
    "lights": [{"position": [0, 5, 5]}]})");
  for (const char* renderer : {"raster", "gl"}) {
    PeakRun run =
        run_cli_measured("render " + quote(dir / "s.json") + " --renderer " + renderer + " --size 64x48 --out " +
                             quote(dir / "o.png") + " --tessellation 4096 --memory-budget 2G",
                         dir);
    if (std::string(renderer) == "gl" && run.result.err.find("has no OSMesa") != std::string::npos) continue;
    SCOPED_TRACE(renderer);
    expect_refused_early(run,
                         {"--tessellation 4096 with 10 tori, cylinders and capsules needs about",
                          "of triangles to draw (170885120 of them)", "2.0 GiB"},
                         2048);
  }
  // The raycaster solves the tori and draws no tessellation: it renders.
  EXPECT_EQ(run_cli("render " + quote(dir / "s.json") + " --renderer raytrace --size 32x24 --out " +
                    quote(dir / "o.png") + " --tessellation 4096 --memory-budget 2G")
                .exit_code,
            0);
}

TEST(MemoryBudget, ATextureIsChargedFromItsHeaderBeforeItIsDecoded) {
  // A 4096x4096 PNG header in 69 bytes: 192 MiB of float texels and 128 MiB to decode.
  auto dir = temp_dir();
  auto be32 = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  write_bytes(dir / "big.png", "\x89PNG\r\n\x1a\n"s + be32(13) + "IHDR" + be32(4096) + be32(4096) +
                                   "\x08\x02\x00\x00\x00"s + be32(0) + be32(4) + "IDATjunk" + be32(0) + be32(0) +
                                   "IEND" + be32(0));
  write_bytes(dir / "s.json", R"({"materials": {"wood": {"texture": "big.png"}},
    "spheres": [{"center": [0, 0, 0], "radius": 1, "material": "wood"}], "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}})");
  PeakRun run = run_cli_measured(
      "render " + quote(dir / "s.json") + " --out " + quote(dir / "o.png") + " --memory-budget 64M", dir);
  expect_refused_early(run, {"big.png: a 4096x4096 texture needs about", "to decode and keep"}, 64);
  // A header claiming 60000x60000 is still refused by the texture side limit, whatever the budget.
  write_bytes(dir / "big.png", "\x89PNG\r\n\x1a\n"s + be32(13) + "IHDR" + be32(60000) + be32(60000) +
                                   "\x08\x02\x00\x00\x00"s + be32(0) + be32(4) + "IDATjunk" + be32(0) + be32(0) +
                                   "IEND" + be32(0));
  expect_bad_input(
      run_cli("render " + quote(dir / "s.json") + " --out " + quote(dir / "o.png") + " --memory-budget none"),
      {"big.png: the image is 60000x60000, larger than the texture limit of 8192x8192"});
}

TEST(MemoryBudget, FrameBuffersAndSamplesAreRefusedBeforeLoading) {
  auto dir = temp_dir();
  write_bytes(dir / "m.obj", triangle_obj());
  expect_refused_early(run_cli_measured("render " + quote(dir / "m.obj") + " --out " + quote(dir / "o.png") +
                                            " --size 8000x8000 --memory-budget 1G",
                                        dir),
                       {"--size 8000x8000: would need about 6.0 GiB of frame buffers", "1.0 GiB"}, 1024);
  expect_refused_early(run_cli_measured("render " + quote(dir / "m.obj") + " --out " + quote(dir / "o.png") +
                                            " --size 640x480 --spp 256 --memory-budget 1G",
                                        dir),
                       {"--spp 256 at 640x480: the samples' frame of 10240x7680", "7.3 GiB"}, 1024);
  expect_bad_input(run_cli("render " + quote(dir / "m.obj") + " --out " + quote(dir / "o.png") + " --memory-budget 0"),
                   {"--memory-budget", "expected a size from 1M to 1024T", "got 0"});
}

TEST(MemoryBudget, TheRaycastersStructureIsEstimatedAtItsEntry) {
  // 20 000 triangles need about 2.4 MiB of BVH: over a 1 MiB budget (the scene alone is about 0.7 MiB).
  std::string positions, triangles;
  for (int i = 0; i < 20000; ++i) {
    const std::string x = std::to_string(i);
    positions += std::string(i ? "," : "") + "[" + x + ",0,0],[" + x + ",1,0],[" + x + ",0,1]";
    triangles += std::string(i ? "," : "") + "[" + std::to_string(3 * i) + "," + std::to_string(3 * i + 1) + "," +
                 std::to_string(3 * i + 2) + "]";
  }
  Scene scene = parse_scene_json(
      R"({"meshes": [{"positions": [)" + positions + R"(], "triangles": [)" + triangles + "]}]}", ".", "t.json");
  scene.camera.width = scene.camera.height = 8;
  RenderOptions options;
  options.memory = MemoryBudget::of(1ull << 20);
  try {
    render_with("raytrace", scene, options);
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the raycaster's --accel bvh over the scene's 20000 primitives needs "
                                         "about 2.4 MiB ("),
              std::string::npos)
        << e.what();
  }
  options.memory = MemoryBudget::of(64ull << 20);
  EXPECT_NO_THROW(render_with("raytrace", scene, options));
}

}  // namespace
}  // namespace rastray::test
