// heightmap_bake as a program: a bake writes a loadable track folder and a summary; bad input is
// a clear error and a non-zero exit.
#include <gtest/gtest.h>

#include <fstream>

#include "singletrack/surfaces.hpp"
#include "singletrack/text_format.hpp"
#include "singletrack/track.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

namespace fs = std::filesystem;

// A 10 x 6 m plane rising along x (z = 0.1 x), two materials, and an obstacle node.
void write_plane_obj(const fs::path& path) {
  std::ofstream obj(path);
  obj << "mtllib plane.mtl\n";
  for (int j = 0; j <= 6; ++j)
    for (int i = 0; i <= 10; ++i) obj << "v " << i << ' ' << j << ' ' << 0.1 * i << '\n';
  obj << "o ground\nusemtl asphalt_road\n";
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 10; ++i) {
      if (i == 5) obj << "usemtl grass_verge\n";
      if (i == 0 && j > 0) obj << "usemtl asphalt_road\n";
      const int a = j * 11 + i + 1;
      obj << "f " << a << ' ' << a + 1 << ' ' << a + 12 << "\nf " << a << ' ' << a + 12 << ' '
          << a + 11 << '\n';
    }
  obj << "o obstacle_block\nusemtl stone\nv 2 2 0\nv 3 2 0\nv 3 3 0\nv 2 3 0\nv 2.5 2.5 1\n"
      << "f 78 79 81\nf 79 80 81\nf 80 81 78\n";
  std::ofstream(path.parent_path() / "plane.mtl")
      << "newmtl asphalt_road\nKd 0.2 0.2 0.2\nnewmtl grass_verge\nKd 0.1 0.6 0.1\n"
      << "newmtl stone\nKd 0.5 0.5 0.5\n";
}

TEST(HeightmapBakeCli, BakesALoadableTrackWithSummary) {
  test::TempDir dir;
  write_plane_obj(dir / "plane.obj");
  test::write_file(dir / "layout.toml",
                   "name = \"ramp\"\ncenterline = \"line.csv\"\n[start]\nx = 1.0\ny = 3.0\n"
                   "heading_deg = 0.0\n[[checkpoint]]\nx = 8.0\ny = 3.0\nheading_deg = 0.0\n");
  test::write_file(dir / "line.csv", "x,y,z\n1,3,0.1\n2,3,0.2\n3,3,0.3\n");
  const auto r = test::run_process({HEIGHTMAP_BAKE_PATH, (dir / "plane.obj").string(), "--out",
                                    (dir / "out").string(), "--cell", "0.25", "--threads", "2",
                                    "--layout", (dir / "layout.toml").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line : {"triangles: 120 ground, 3 in 1 obstacles", "grid:      41 x 25",
                           "rays:      1025, hits 1025, holes 0", "M rays/s on 2 thread(s)"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  const Track t = load_track_folder(dir / "out");
  EXPECT_EQ(t.name, "ramp");
  EXPECT_EQ(t.mesh_file, "plane.obj");  // copied in beside the heightmap
  EXPECT_TRUE(fs::exists(dir / "out/plane.obj"));
  EXPECT_NEAR(t.heightmap.height(7.3, 2.2), 0.73, 1e-5);
  const auto& s = SurfaceTable::standard();
  EXPECT_EQ(s.by_id(t.heightmap.surface_at(2.1, 4.0)).name, "asphalt_dry");
  EXPECT_EQ(s.by_id(t.heightmap.surface_at(7.9, 4.0)).name, "grass");
  ASSERT_EQ(t.obstacles.size(), 1u);
  EXPECT_EQ(s.by_id(t.obstacles[0].surface).name, "rock");
  EXPECT_EQ(t.checkpoints.size(), 1u);
  EXPECT_EQ(t.centerline.size(), 3u);
  EXPECT_DOUBLE_EQ(t.start.x, 1.0);
}

// Every name the bake writes into track.toml reads back as it went in: the track's name (quotes,
// a backslash, a comma, a line break, non-ASCII letters), the render mesh's file name and the
// centerline's.
TEST(HeightmapBakeCli, NamesWithAnyCharactersReadBack) {
  test::TempDir dir;
  const std::string mesh = "plane \"q\", \\ Øre.obj", line = "line 'a' \"b\".csv";
  write_plane_obj(dir / "plane.obj");
  fs::rename(dir / "plane.obj", dir / mesh);
  const std::string name = "my \"quoted\" track, with \\ and\na second line: Zürich";
  const auto r =
      test::run_process({HEIGHTMAP_BAKE_PATH, (dir / mesh).string(), "--out",
                         (dir / "out").string(), "--cell", "0.5", "--name", name, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Track t = load_track_folder(dir / "out");
  EXPECT_EQ(t.name, name);
  EXPECT_EQ(t.mesh_file, mesh);
  EXPECT_TRUE(fs::exists(dir / "out" / mesh));
  // A layout (make_track's, or a person's) naming the track and its centerline file.
  const std::string layout_name = "lap \"2\", \\ Øre";
  test::write_file(dir / "layout.toml", "name = " + io::toml_string(layout_name) +
                                            "\ncenterline = " + io::toml_string(line) +
                                            "\n[start]\nx = 1.0\ny = 3.0\nheading_deg = 0.0\n");
  test::write_file(dir / line, "x,y,z\n1,3,0.1\n2,3,0.2\n3,3,0.3\n");
  const auto l = test::run_process({HEIGHTMAP_BAKE_PATH, (dir / mesh).string(), "--out",
                                    (dir / "out2").string(), "--cell", "0.5", "--layout",
                                    (dir / "layout.toml").string(), "--quiet"});
  ASSERT_EQ(l.exit_code, 0) << l.err;
  const Track u = load_track_folder(dir / "out2");
  EXPECT_EQ(u.name, layout_name);
  EXPECT_EQ(u.centerline.size(), 3u);
  EXPECT_EQ(u.centerline_file, line);
}

TEST(HeightmapBakeCli, QuietModePrintsNothing) {
  test::TempDir dir;
  write_plane_obj(dir / "plane.obj");
  const auto r = test::run_process({HEIGHTMAP_BAKE_PATH, (dir / "plane.obj").string(), "--out",
                                    (dir / "out").string(), "--resolution", "64", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(load_track_folder(dir / "out").heightmap.width(), 64);
}

struct BadBake {
  std::string what;
  std::vector<std::string> args;  // after MESH
  std::string mesh_text;          // written as mesh.obj ("" = the good plane)
  std::string expect;             // in stderr
};

TEST(HeightmapBakeCli, BadInputIsAClearErrorAndANonZeroExit) {
  test::TempDir dir;
  write_plane_obj(dir / "plane.obj");
  test::write_file(dir / "file", "not a folder");
  const std::vector<BadBake> cases = {
      {"unreadable mesh", {"--cell", "1"}, "\x01\x02 garbage \xff", "cannot import"},
      {"zero triangles", {"--cell", "1"}, "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "mesh.obj"},
      {"degenerate bounds", {"--cell", "1", "--bounds", "5,0,5,4"}, "", "degenerate"},
      {"absurd resolution", {"--resolution", "1000000"}, "", "exceeds the limits"},
      {"no cell or resolution", {}, "", "give --cell or --resolution"},
      {"negative cell", {"--cell", "-1"}, "", "must be positive"},
      {"unknown default surface", {"--cell", "1", "--default-surface", "lava"}, "", "'lava'"},
      {"not writable", {"--cell", "1", "--out", (dir / "file/sub").string()}, "", "cannot create"},
  };
  for (const BadBake& c : cases) {
    fs::path mesh = dir / "plane.obj";
    if (!c.mesh_text.empty()) {
      mesh = dir / "mesh.obj";
      test::write_file(mesh, c.mesh_text);
    }
    std::vector<std::string> argv = {HEIGHTMAP_BAKE_PATH, mesh.string()};
    bool has_out = false;
    for (const auto& a : c.args) has_out |= a == "--out";
    if (!has_out) argv.insert(argv.end(), {"--out", (dir / "out_bad").string()});
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    const auto r = test::run_process(argv);
    EXPECT_NE(r.exit_code, 0) << c.what;
    EXPECT_NE(r.err.find("error:"), std::string::npos) << c.what << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.what << ": " << r.err;
  }
  const auto missing = test::run_process({HEIGHTMAP_BAKE_PATH, (dir / "nope.glb").string(), "--out",
                                          (dir / "o").string(), "--cell", "1"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no such mesh file"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace singletrack
