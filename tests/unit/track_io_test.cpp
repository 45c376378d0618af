// Track folders: track.toml + 16-bit PNG heightmap (+ f32, surfaces), saved and loaded, and
// every malformed file is a clear error naming file, key and reason.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "singletrack/error.hpp"
#include "singletrack/png_image.hpp"
#include "singletrack/surfaces.hpp"
#include "singletrack/track.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

namespace fs = std::filesystem;

Track sample_track() {
  Track t;
  t.name = "sample";
  t.heightmap = Heightmap(33, 17, 0.5, -4.0, 2.0);
  for (int r = 0; r < 17; ++r)
    for (int c = 0; c < 33; ++c) {
      t.heightmap.set_sample(c, r, static_cast<float>(3.0 * std::sin(0.3 * c) + 0.1 * r - 1.0));
      t.heightmap.set_surface(c, r, static_cast<std::uint8_t>((c + r) % 8));
    }
  t.start = {1.0, 5.0, 0.5};
  Obstacle box;
  box.name = "stone";
  box.position = {2.0, 4.0, 0.5};
  box.half_extents = {0.5, 0.25, 0.5};
  box.yaw_rad = 0.25;
  box.surface = SurfaceTable::standard().find("gravel")->id;
  t.obstacles.push_back(box);
  // A square pyramid (base 2 x 2 m, 1 m tall) from a mesh file, scaled, tilted and turned.
  auto pyramid = std::make_shared<TriangleMesh>();
  pyramid->vertices = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0, 0, 0, 1};
  pyramid->indices = {0, 2, 1, 0, 3, 2, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
  Obstacle rock;
  rock.name = "rock";
  rock.shape = ObstacleShape::mesh;
  rock.mesh_file = "obstacles/rock.obj";
  rock.mesh = pyramid;
  rock.position = {6.0, 6.0, -0.1};
  rock.scale = {0.5, 0.75, 1.5};
  rock.yaw_rad = 0.7;
  rock.pitch_rad = 0.1;
  rock.roll_rad = -0.2;
  rock.surface = SurfaceTable::standard().find("rock")->id;
  t.obstacles.push_back(rock);
  for (int i = 0; i <= 15; ++i) t.centerline.push_back({-4.0 + i, 5.0, 0.25 * i});
  t.centerline_file = "centerline.csv";
  return t;
}

TEST(TrackIo, RoundTripKeepsGridHeightsSurfacesStartAndObstacles) {
  test::TempDir dir;
  const Track t = sample_track();
  const HeightQuantisation q = save_track_folder(t, dir.path());
  const Track back = load_track_folder(dir.path());
  EXPECT_EQ(back.name, "sample");
  EXPECT_EQ(back.heightmap.width(), 33);
  EXPECT_EQ(back.heightmap.height(), 17);
  EXPECT_DOUBLE_EQ(back.heightmap.cell_m(), 0.5);
  EXPECT_DOUBLE_EQ(back.heightmap.origin_x(), -4.0);
  EXPECT_DOUBLE_EQ(back.heightmap.origin_y(), 2.0);
  EXPECT_EQ(back.heightmap.samples(), t.heightmap.samples());  // the f32 file is exact
  EXPECT_EQ(back.heightmap.surfaces(), t.heightmap.surfaces());
  EXPECT_NEAR(back.start.heading_rad, 0.5, 1e-12);
  ASSERT_EQ(back.obstacles.size(), 2u);
  EXPECT_NEAR(back.obstacles[0].yaw_rad, 0.25, 1e-12);
  EXPECT_NEAR(back.obstacles[0].half_extents.y, 0.25, 1e-12);
  EXPECT_EQ(back.obstacles[0].surface, t.obstacles[0].surface);
  // The PNG alone spans the 16-bit range: its quantisation step is z_scale.
  EXPECT_NEAR(q.z_offset, t.heightmap.min_height(), 1e-6);
  EXPECT_NEAR(q.z_offset + 65535 * q.z_scale, t.heightmap.max_height(), 1e-5);
}

TEST(TrackIo, MeshObstaclesAndTheCenterlineSurviveTheRoundTrip) {
  test::TempDir dir;
  const Track t = sample_track();
  save_track_folder(t, dir.path());
  EXPECT_TRUE(fs::exists(dir / "obstacles/rock.obj"));
  const Track back = load_track_folder(dir.path());
  ASSERT_EQ(back.obstacles.size(), 2u);
  const Obstacle& rock = back.obstacles[1];
  EXPECT_EQ(rock.shape, ObstacleShape::mesh);
  EXPECT_EQ(rock.name, "rock");
  EXPECT_EQ(SurfaceTable::standard().by_id(rock.surface).name, "rock");
  const TriangleMesh want = obstacle_world_triangles(t.obstacles[1]);
  const TriangleMesh got = obstacle_world_triangles(rock);
  // The same triangles (the importer may un-share vertices): corner by corner.
  ASSERT_EQ(got.triangle_count(), want.triangle_count());
  for (std::size_t i = 0; i < got.indices.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(got.vertices[3 * got.indices[i] + k], want.vertices[3 * want.indices[i] + k],
                  1e-5);
  // The apex: local (0, 0, 1) scaled to 1.5 m, then rolled, pitched and turned about the origin.
  const double apex_x =
      6.0 + 1.5 * (std::cos(0.7) * std::sin(0.1) * std::cos(-0.2) + std::sin(0.7) * std::sin(-0.2));
  const double apex_z = -0.1 + 1.5 * std::cos(0.1) * std::cos(-0.2);
  bool found_apex = false;
  for (std::size_t v = 0; v < got.vertices.size(); v += 3)
    found_apex |= std::fabs(got.vertices[v] - apex_x) < 1e-5 &&
                  std::fabs(got.vertices[v + 2] - apex_z) < 1e-5;
  EXPECT_TRUE(found_apex);
  ASSERT_EQ(back.centerline.size(), t.centerline.size());
  EXPECT_DOUBLE_EQ(back.centerline[7].x, t.centerline[7].x);
  EXPECT_DOUBLE_EQ(back.centerline[7].z, t.centerline[7].z);
  EXPECT_FALSE(back.centerline_closed);
}

TEST(TrackIo, BoxTrianglesFaceOutward) {
  Obstacle box;
  box.position = {1, 2, 3};
  box.half_extents = {1, 2, 0.5};
  const TriangleMesh m = obstacle_world_triangles(box);
  ASSERT_EQ(m.triangle_count(), 12u);
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const float* a = &m.vertices[3 * m.indices[t]];
    const float* b = &m.vertices[3 * m.indices[t + 1]];
    const float* c = &m.vertices[3 * m.indices[t + 2]];
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double cx = (a[0] + b[0] + c[0]) / 3 - 1, cy = (a[1] + b[1] + c[1]) / 3 - 2,
                 cz = (a[2] + b[2] + c[2]) / 3 - 3;
    EXPECT_GT(nx * cx + ny * cy + nz * cz, 0.0) << "triangle " << t / 3;
  }
}

TEST(TrackIo, PngOnlyHeightsAreWithinHalfAQuantisationStep) {
  test::TempDir dir;
  const Track t = sample_track();
  SaveOptions opt;
  opt.write_f32 = false;
  const HeightQuantisation q = save_track_folder(t, dir.path(), opt);
  const Track back = load_track_folder(dir.path());
  for (std::size_t i = 0; i < t.heightmap.samples().size(); ++i)
    EXPECT_NEAR(back.heightmap.samples()[i], t.heightmap.samples()[i], q.z_scale * 0.5 + 1e-6);
}

TEST(TrackIo, PngRowsRunAlongXAtIncreasingY) {
  test::TempDir dir;
  Track t = sample_track();
  save_track_folder(t, dir.path());
  const GrayImage img = read_gray_png(dir / "heightmap.png", 16, "t", "k");
  ASSERT_EQ(img.width, 33);
  // Row 16 (top y) column 0 holds the sample at (origin_x, origin_y + 16 cell): the highest
  // row term 0.1 * r makes row 16 brighter than row 0 at column 0.
  EXPECT_GT(img.pixels[16 * 33], img.pixels[0]);
}

class BadTrack : public ::testing::Test {
 protected:
  void SetUp() override {
    save_track_folder(sample_track(), dir.path());
    toml_text = test::read_file(dir / "track.toml");
  }
  void replace(const std::string& from, const std::string& to) {
    const auto at = toml_text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    toml_text.replace(at, from.size(), to);
    test::write_file(dir / "track.toml", toml_text);
  }
  // Loading fails with an InputError whose key and reason contain these.
  void expect_error(const std::string& key, const std::string& reason) {
    try {
      load_track_folder(dir.path());
      ADD_FAILURE() << "accepted:\n" << toml_text;
    } catch (const InputError& e) {
      EXPECT_NE(e.file().find("track.toml"), std::string::npos) << e.what();
      EXPECT_NE(e.key().find(key), std::string::npos) << e.what();
      EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    }
  }
  test::TempDir dir;
  std::string toml_text;
};

TEST_F(BadTrack, MissingKey) {
  replace("cell_m = 0.5", "");
  expect_error("heightmap.cell_m", "missing");
}
TEST_F(BadTrack, WrongType) {
  replace("width = 33", "width = \"wide\"");
  expect_error("heightmap.width", "expected an integer");
}
TEST_F(BadTrack, NanValue) {
  replace("cell_m = 0.5", "cell_m = nan");
  expect_error("heightmap.cell_m", "finite");
}
TEST_F(BadTrack, NegativeCell) {
  replace("cell_m = 0.5", "cell_m = -0.5");
  expect_error("heightmap.cell_m", "must be in (0, 1000]");
}
TEST_F(BadTrack, AbsurdSize) {
  replace("width = 33", "width = 100000");
  expect_error("heightmap.width", "must be in");
}
TEST_F(BadTrack, UnknownKey) {
  replace("[start]", "[start]\nspeed = 3.0");
  expect_error("start.speed", "unknown key");
}
TEST_F(BadTrack, DimensionsDisagreeWithThePng) {
  replace("width = 33", "width = 32");
  expect_error("heightmap.png", "33x17");
}
TEST_F(BadTrack, PathLeavingTheFolder) {
  replace("png = \"heightmap.png\"", "png = \"../heightmap.png\"");
  expect_error("heightmap.png", "'..'");
}
TEST_F(BadTrack, AbsolutePath) {
  replace("png = \"heightmap.png\"", "png = \"/etc/passwd\"");
  expect_error("heightmap.png", "absolute");
}
TEST_F(BadTrack, LinkLeavingTheFolder) {
  test::TempDir outside;
  fs::copy_file(dir / "heightmap.png", outside / "real.png");
  fs::create_symlink(outside / "real.png", dir / "link.png");
  replace("png = \"heightmap.png\"", "png = \"link.png\"");
  expect_error("heightmap.png", "outside its folder");
}
TEST_F(BadTrack, MissingPng) {
  fs::remove(dir / "heightmap.png");
  expect_error("heightmap.png", "not found");
}
TEST_F(BadTrack, CorruptPng) {
  test::write_file(dir / "heightmap.png", "\x89PNG\r\n\x1a\nthis is not a png");
  expect_error("heightmap.png", "heightmap.png");
}
TEST_F(BadTrack, EightBitHeightmap) {
  GrayImage img;
  img.width = 33;
  img.height = 17;
  img.bit_depth = 8;
  img.pixels.assign(33 * 17, 7);
  write_gray_png(dir / "heightmap.png", img);
  expect_error("heightmap.png", "16-bit");
}
TEST_F(BadTrack, ShortFloatFile) {
  test::write_file(dir / "heightmap.f32", std::string(100, '\0'));
  expect_error("heightmap.f32", "expected width*height*4");
}
TEST_F(BadTrack, NanInFloatFile) {
  std::string bytes = test::read_file(dir / "heightmap.f32");
  const char nan_le[4] = {0, 0, char(0xc0), 0x7f};
  bytes.replace(40, 4, nan_le, 4);
  test::write_file(dir / "heightmap.f32", bytes);
  expect_error("heightmap.f32", "byte offset 40");
}
TEST_F(BadTrack, UnknownSurfaceId) {
  GrayImage ids;
  ids.width = 33;
  ids.height = 17;
  ids.bit_depth = 8;
  ids.pixels.assign(33 * 17, 0);
  ids.pixels[33 * 2 + 5] = 200;
  write_gray_png(dir / "surfaces.png", ids);
  expect_error("surfaces.png", "pixel (5, 2) has unknown surface id 200");
}
TEST_F(BadTrack, StartOutsideTheTerrain) {
  replace("x = 1.0", "x = 1000.0");
  expect_error("start.x", "outside");
}
TEST_F(BadTrack, UnknownObstacleShape) {
  replace("shape = \"box\"", "shape = \"cone\"");
  expect_error("obstacle[0].shape", "unknown obstacle shape 'cone'");
}
TEST_F(BadTrack, MissingObstacleMesh) {
  fs::remove(dir / "obstacles/rock.obj");
  expect_error("obstacle[1].mesh", "no such mesh file");
}
TEST_F(BadTrack, ObstacleMeshLeavingTheFolder) {
  replace("mesh = \"obstacles/rock.obj\"", "mesh = \"../rock.obj\"");
  expect_error("obstacle[1].mesh", "'..'");
}
TEST_F(BadTrack, ObstacleMeshThatIsNotAMesh) {
  test::write_file(dir / "obstacles/rock.obj", "this is not\na mesh at all\n");
  expect_error("obstacle[1].mesh", "rock.obj");
}
TEST_F(BadTrack, ObstacleMeshWithANanVertex) {
  test::write_file(dir / "obstacles/rock.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n");
  expect_error("obstacle[1].mesh", "not finite");
}
TEST_F(BadTrack, ZeroObstacleScale) {
  replace("scale = [0.5, 0.75, 1.5]", "scale = [0.5, 0.0, 1.5]");
  expect_error("obstacle[1].scale", "zero");
}
TEST_F(BadTrack, CenterlinePointsTooFarApart) {
  test::write_file(dir / "centerline.csv", "x,y,z\n0,0,0\n1,0,0\n4,0,0\n");
  expect_error("centerline", "centerline.csv line 4: 3 m from the previous point");
}
TEST_F(BadTrack, CenterlineWithANan) {
  test::write_file(dir / "centerline.csv", "x,y,z\n0,0,0\n1,nan,0\n");
  expect_error("centerline", "line 3: 'nan' is not a finite number");
}
TEST_F(BadTrack, CenterlineRowWithTwoNumbers) {
  test::write_file(dir / "centerline.csv", "0,0,0\n1,0\n");
  expect_error("centerline", "line 2: expected three numbers");
}
TEST_F(BadTrack, OpenCenterlineCalledClosed) {
  replace("centerline_closed = false", "centerline_closed = true");
  expect_error("centerline", "must end within 2");
}
TEST_F(BadTrack, MissingRenderMesh) {
  replace("name = \"sample\"", "name = \"sample\"\nmesh = \"track.glb\"");
  expect_error("mesh", "no such file");
}
TEST_F(BadTrack, MalformedToml) {
  replace("[start]", "[start");
  expect_error("line", "");
}

TEST(TrackIo, ResolveFindsContentNamesProceduralSpecsAndPaths) {
  EXPECT_EQ(resolve_track("hills", ".", "s.toml", "track").name, "hills");
  EXPECT_EQ(resolve_track("flat:size_m=50", ".", "s.toml", "track").heightmap.width(), 51);
  test::TempDir dir;
  save_track_folder(sample_track(), dir / "mine");
  EXPECT_EQ(resolve_track((dir / "mine").string(), ".", "s.toml", "track").name, "sample");
  EXPECT_EQ(resolve_track("mine/track.toml", dir.path(), "s.toml", "track").name, "sample");
  try {
    resolve_track("no_such_track", ".", "s.toml", "track");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "track");
    EXPECT_NE(e.reason().find("no such track"), std::string::npos);
  }
}

}  // namespace
}  // namespace singletrack
