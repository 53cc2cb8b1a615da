// Issue 22, findings 3 to 8, each as the command that showed it: a trace's records are checked
// against its header; robot inputs are finite and bounded like box worlds; every combination
// that decides memory or time is refused before any work, naming the option and the limit;
// and the smaller ones (a damaged frame length, strict scene numbers, render3d's .png, a
// record past the record limit, trace diff's exit code).

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/run_command.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

namespace fs = std::filesystem;

CommandResult fdit(const std::string& args, const std::string& env = "") {
  return runCommand(env + (env.empty() ? "" : " ") + "timeout 120 " + fditCommand(args));
}
std::string scene(const std::string& name) {
  return std::string(FDIT_SOURCE_DIR) + "/scenes/" + name;
}

class Limits : public TraceTest {
 protected:
  std::string planned(const std::string& scene_file, const std::string& name,
                      const std::string& extra = "") {
    const auto r = fdit("plan --scene " + scene(scene_file) + " --planner eit --batches 2 " +
                        extra + " --trace " + file(name));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return file(name);
  }
  // Exit code 2 and one line that holds `expected`.
  void expectRefused(const std::string& args, const std::string& expected,
                     const std::string& env = "") {
    const auto r = fdit(args, env);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  // A robot scene of its own: two links on a slide, `world` its robot.world list.
  std::string robotScene(const std::string& name, const std::string& world,
                         const std::string& box = "0.4 0.05 0.05") {
    spit(file(name),
         "dimension: 2\nstart: [0, 0.5]\ngoal: {state: [0.3, -0.5]}\nresolution: 0.01\n"
         "robot:\n  urdf_text: |\n"
         "    <robot name='arm'>\n"
         "      <link name='base'><collision><geometry><box size='0.2 0.2 0.1'/></geometry>"
         "</collision></link>\n"
         "      <link name='slide'/>\n"
         "      <link name='upper'><collision><origin xyz='0.2 0 0.2'/><geometry><box size='" +
             box +
             "'/></geometry></collision></link>\n"
             "      <joint name='x' type='prismatic'><parent link='base'/><child link='slide'/>"
             "<axis xyz='1 0 0'/><limit lower='-0.5' upper='0.5' effort='1' velocity='1'/>"
             "</joint>\n"
             "      <joint name='shoulder' type='revolute'><parent link='slide'/>"
             "<child link='upper'/><axis xyz='0 0 1'/><limit lower='-1.5' upper='1.5' "
             "effort='1' velocity='1'/></joint>\n"
             "    </robot>\n" +
             world);
    return file(name);
  }
};

// Finding 3: a corridor header followed by another scene's records validated, and rendered a
// path through the walls.
TEST_F(Limits, RecordsOfAnotherRunBehindAHeaderAreRefusedByEveryReader) {
  const std::string corridor = planned("corridor-2d.yaml", "corridor.jsonl");
  const std::string other = planned("narrow-r2.yaml", "narrow.jsonl");
  const std::string a = slurp(corridor), b = slurp(other);
  spit(file("spliced.jsonl"), a.substr(0, a.find('\n') + 1) + b.substr(b.find('\n') + 1));
  const std::string spliced = file("spliced.jsonl");
  const std::string why =
      "is not the start (0.1, 0.15) of the embedded scene; the records are "
      "not of this header's run";
  expectRefused("trace validate " + spliced, why);
  expectRefused("trace info " + spliced, why);
  expectRefused("render " + spliced + " --out " + file("x.png"), why);
  expectRefused("trace export " + spliced + " --csv " + file("csv"), why);
  expectRefused("inspect " + spliced + " --screenshot " + file("x.png"), why);
  EXPECT_FALSE(fs::exists(file("x.png")));
  // The same records behind their own header read as before.
  EXPECT_EQ(fdit("trace validate " + other).exit_code, 0);
}

// Finding 4: NaN in a URDF passed and the body vanished; a robot's world boxes escaped the box
// limit (110,016 made `plan --time 1` take 52 s).
TEST_F(Limits, RobotGeometryIsFiniteAndItsWorldCountsAgainstTheBoxLimit) {
  const std::string world =
      "  world:\n    - {size: [0.1, 0.1, 0.1], xyz: [2, 2, 0]}\n"
      "    - {size: [0.1, 0.1, 0.1], xyz: [-2, 2, 0]}\n"
      "    - {size: [0.1, 0.1, 0.1], xyz: [2, -2, 0]}\n";
  const std::string ok = robotScene("ok.yaml", world);
  const auto check = fdit("scene check " + ok);
  ASSERT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("3 links (2 collision primitives)"), std::string::npos)
      << check.output;
  expectRefused("scene check " + robotScene("nan.yaml", world, "nan nan nan"),
                "cannot read the URDF: Unable to parse component [nan] to a double");
  expectRefused("scene check " + ok,
                "robot.world lists 3 boxes, above the limit of 2 obstacle boxes in a scene "
                "(FDIT_MAX_SCENE_BOXES=<boxes> raises it)",
                "FDIT_MAX_SCENE_BOXES=2");
  expectRefused("plan --scene " + ok + " --planner eit --time 1", "robot.world lists 3 boxes",
                "FDIT_MAX_SCENE_BOXES=2");
  expectRefused(
      "scene check " +
          robotScene("far.yaml", "  world:\n    - {size: [1e300, 1, 1], xyz: [0, 0, 0]}\n"),
      "expected edge lengths above 0 and up to 10000 m for world box 1 size");
}

// Finding 4, the time: the free-fraction estimate of `scene check` stops at its budget like a
// run at its limit, saying how many samples it drew.
TEST_F(Limits, SceneCheckStopsItsEstimateAtItsBudget) {
  const auto r = fdit("scene check " + scene("dw-r16.yaml") + " --samples 100000000");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(" of the 100000000 asked for: the estimate's 5 s ran out)"),
            std::string::npos)
      << r.output;
}

// Finding 5: combinations that decide memory or time failed after the work, as internal
// errors; each is refused first, naming the options and the limit.
TEST_F(Limits, ImageSizesWindowsAndNamesAreCheckedBeforeAnyWork) {
  const std::string t = planned("corridor-2d.yaml", "t.jsonl");
  expectRefused("render3d --scene " + scene("darko-shelf.yaml") +
                    " --supersample 8 --size 4096x4096 --out " + file("a.png"),
                "--size 4096x4096 with --supersample 8: the image would be 32768 x 32768 px, and "
                "it is drawn at most 16384 px each way");
  expectRefused("render3d --scene " + scene("darko-shelf.yaml") +
                    " --supersample 4 --size 4096x4096 --out " + file("a.png"),
                "--size 4096x4096 with --supersample 4: the image would be 16384 x 16384 px, 3 "
                "GiB in memory, above the limit of 1 GiB for the pixels of one image in memory "
                "(FDIT_MAX_IMAGE_BYTES=<bytes> raises it)");
  expectRefused("render " + t + " --size 20000x20000 --dpi 150 --out " + file("a.png"),
                "--size 20000x20000 at --dpi 150: the image would be 31250 x 31250 px, 6.4 GiB in "
                "memory, above the limit of 1 GiB for the pixels of one image in memory");
  expectRefused("render " + t + " --size 20000x20000 --dpi 157 --out " + file("a.png"),
                "the image would be 32708 x 32708 px");
  expectRefused("render " + t + " --window 0,0,1e-300,1e-300 --out " + file("a.png"),
                "--window spans 1e-300, less than 1/1e+09 of the run's bounds (1 along their "
                "widest axis)");
  // An SVG has no pixels to count.
  const auto svg = fdit("render " + t + " --size 20000x20000 --dpi 150 --out " + file("a.svg"));
  EXPECT_EQ(svg.exit_code, 0) << svg.output;
  EXPECT_FALSE(fs::exists(file("a.png")));
}

// Finding 5 and 7: a gallery figure name of 300 characters failed at the file system, names of
// 240-255 at the '.partial' temporary, and for_each of 100,000 values started as many panels.
TEST_F(Limits, GalleryNamesAndForEachAreBoundedWhenTheRecipeIsRead) {
  const std::string run =
      "run: {scene: " + scene("corridor-2d.yaml") + ", planner: eit, batches: 1}\n";
  spit(file("long.yaml"),
       "figure: " + std::string(300, 'f') + "\n" + run + "panels:\n  - name: a\n");
  expectRefused("gallery " + file("long.yaml") + " --out " + file("g"),
                "long.yaml:1:9: expected a figure name of a-z, 0-9, '-' and '_' (it begins file "
                "names), at most 200 characters");
  spit(file("panel.yaml"),
       "figure: f\n" + run + "panels:\n  - name: " + std::string(240, 'p') + "\n");
  expectRefused("gallery " + file("panel.yaml") + " --out " + file("g"),
                "panel.yaml:4:11: the panel's files would begin with a name of 242 characters");
  std::string values;
  for (int i = 1; i <= 100000; ++i) values += (i > 1 ? "," : "") + std::to_string(i);
  spit(file("many.yaml"), "figure: f\n" + run +
                              "panels:\n  - {name: 'b{batch}', kind: slice, moment: batch, "
                              "for_each: {batch: [" +
                              values + "]}}\n");
  expectRefused("gallery " + file("many.yaml") + " --out " + file("g"),
                "for_each.batch lists 100000 values; a recipe makes at most 1000 panels (each one "
                "a process), 0 before this one");
  EXPECT_FALSE(fs::exists(file("g")));
}

// Finding 8: the smaller ones.
TEST_F(Limits, TheSmallerFindings) {
  // A damaged frame length mid-file is damage, not a cut (exit 2, not 1 with 0 records).
  const std::string bin = planned("corridor-2d.yaml", "t.fdtrace");
  std::string bytes = slurp(bin);
  const std::size_t header =
      8 + 8 +
      (static_cast<unsigned char>(bytes[8]) | static_cast<unsigned char>(bytes[9]) << 8 |
       static_cast<unsigned char>(bytes[10]) << 16 | static_cast<unsigned char>(bytes[11]) << 24);
  bytes[header + 2] = '\x7f';  // the first record's length: now about 8 MB, past the file's end
  spit(file("damaged.fdtrace"), bytes);
  expectRefused(
      "trace validate " + file("damaged.fdtrace"),
      "reaches past the end of the file, but the next record (seq 1) follows whole at byte");
  // A cut file is still a cut file.
  spit(file("cut.fdtrace"), slurp(bin).substr(0, slurp(bin).size() - 10));
  EXPECT_EQ(fdit("trace validate " + file("cut.fdtrace")).exit_code, 1);

  // Path files honour FDIT_MAX_INPUT_BYTES; their numbers are finite decimals.
  std::string waypoints;
  for (int i = 0; i < 1000; ++i) waypoints += "0 0 0 0 0 0 0 0.000" + std::to_string(i) + "\n";
  spit(file("path.txt"), waypoints);  // 24 KB; the scene and its URDF are below 16 KB each
  const std::string render3d = "render3d --scene " + scene("darko-shelf.yaml") +
                               " --config path --out " + file("p.png") + " --path ";
  expectRefused(render3d + file("path.txt"),
                "the path file is larger than the limit of 15.6 KiB for a scene, URDF, recipe or "
                "path file",
                "FDIT_MAX_INPUT_BYTES=16000");
  spit(file("hex.txt"), "0 0 0 0 0 0 0 0x10\n");
  expectRefused(render3d + file("hex.txt"), "hex.txt:1: expected finite numbers, got '0x10'");

  // Scene numbers as strict as --set: no hex, no quoted text.
  const std::string base = "dimension: 2\nbounds: [0, 1]\nstart: [0.1, 0.1]\n";
  spit(file("hex.yaml"), base + "goal: {state: [0.9, 0.9], tolerance: 0x10}\n");
  expectRefused("scene check " + file("hex.yaml"),
                "hex.yaml:4:38: expected a finite number for goal tolerance, got '0x10'");
  spit(file("quoted.yaml"), base + "goal: {state: [0.9, \"0.5\"]}\n");
  expectRefused("scene check " + file("quoted.yaml"),
                "quoted.yaml:4:21: expected a number for goal state[1], got the quoted text '0.5' "
                "(write numbers without quotes)");
  expectRefused("plan --scene " + scene("corridor-2d.yaml") + " --planner eit --set v_min=0x10",
                "v_min");

  // render3d writes PNG: another extension is refused, not written as PNG bytes under it.
  expectRefused(
      "render3d --scene " + scene("darko-shelf.yaml") + " --out " + file("x.jpg"),
      "--out " + file("x.jpg") + ": render3d writes PNG images, so the name ends in .png");
  EXPECT_FALSE(fs::exists(file("x.jpg")));

  // A batch record past the record limit: refused before the run (it would not read back).
  expectRefused("plan --scene " + scene("corridor-2d.yaml") +
                    " --planner eit --batches 1 --set samples_per_batch=1000000 --trace " +
                    file("big.jsonl"),
                "--trace: samples_per_batch=1000000 in 2-D makes batch records of at least 18.1 "
                "MiB, above the limit of 16 MiB for one trace record");
  EXPECT_FALSE(fs::exists(file("big.jsonl")));
  // ... and said after it when a record passed it all the same.
  const auto warned = fdit("plan --scene " + scene("corridor-2d.yaml") +
                               " --planner eit --batches 1 --set samples_per_batch=100 --trace " +
                               file("small.jsonl"),
                           "FDIT_MAX_RECORD_BYTES=3000");
  EXPECT_EQ(warned.exit_code, 0) << warned.output;
  EXPECT_NE(warned.output.find("(a batch record) is "), std::string::npos) << warned.output;
  EXPECT_NE(warned.output.find("reading the trace needs FDIT_MAX_RECORD_BYTES="), std::string::npos)
      << warned.output;
}

}  // namespace
}  // namespace fdit::trace
