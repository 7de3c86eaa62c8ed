// Unusable clouds are errors naming the file and the problem, never an empty frame: clouds written
// here field by field (64 x 48, a plane 1 m in front of a pinhole camera), each broken in one way.
#include "frame_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "groundcell/error.hpp"

namespace groundcell::perception {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 64, kH = 48;
constexpr double kF = 52.5, kCx = 31.5, kCy = 23.5;

/** One PCD field: name, TYPE letter, SIZE in bytes, COUNT. */
struct Field {
  std::string name;
  char type;
  int size;
  int count = 1;
};

/** The values of one point, one per field (a COUNT > 1 field repeats its value). */
using PointFn = std::function<std::vector<double>(int u, int v)>;

const std::vector<Field> kXyzRgba = {{"x", 'F', 4}, {"y", 'F', 4}, {"z", 'F', 4}, {"rgba", 'U', 4}};

/** The plane z = 1 m seen by the pinhole kF/kCx/kCy, mid-grey. */
std::vector<double> Plane(int u, int v) {
  const double z = 1.0;
  return {(u - kCx) * z / kF, (v - kCy) * z / kF, z, static_cast<double>(0xFF808080U)};
}

void PutValue(std::string& out, const Field& f, double value) {
  char bytes[8] = {};
  if (f.type == 'F' && f.size == 4) {
    const float x = static_cast<float>(value);
    std::memcpy(bytes, &x, 4);
  } else if (f.type == 'F' && f.size == 8) {
    std::memcpy(bytes, &value, 8);
  } else if (f.type == 'U' && f.size == 4) {
    const uint32_t x = static_cast<uint32_t>(value);
    std::memcpy(bytes, &x, 4);
  } else if (f.type == 'U' && f.size == 1) {
    bytes[0] = static_cast<char>(static_cast<uint32_t>(value) & 0xFF);
  } else {
    ADD_FAILURE() << "PutValue: no encoding for " << f.type << f.size;
  }
  out.append(bytes, static_cast<size_t>(f.size));
}

/** Writes an organised PCD, binary or ascii; `ascii_token` may replace one ASCII token (u, v, field). */
void WritePcd(const std::string& path, const std::vector<Field>& fields, bool ascii, const PointFn& point,
              const std::string& bad_token = "") {
  std::ostringstream h;
  h << "# .PCD v0.7\nVERSION 0.7\nFIELDS";
  for (const Field& f : fields) h << ' ' << f.name;
  h << "\nSIZE";
  for (const Field& f : fields) h << ' ' << f.size;
  h << "\nTYPE";
  for (const Field& f : fields) h << ' ' << f.type;
  h << "\nCOUNT";
  for (const Field& f : fields) h << ' ' << f.count;
  h << "\nWIDTH " << kW << "\nHEIGHT " << kH << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << kW * kH << "\nDATA "
    << (ascii ? "ascii" : "binary") << "\n";
  std::string body;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const std::vector<double> values = point(u, v);
      std::ostringstream line;
      line.precision(9);
      for (size_t i = 0; i < fields.size(); ++i) {
        for (int k = 0; k < fields[i].count; ++k) {
          if (ascii) {
            if (i + k > 0) line << ' ';
            if (!bad_token.empty() && u == 5 && v == 2 && i == 2) {
              line << bad_token;
            } else if (std::isnan(values[i])) {
              line << "nan";
            } else {
              line << (fields[i].type == 'U' ? std::to_string(static_cast<uint64_t>(values[i])) : [&] {
                std::ostringstream s;
                s.precision(9);
                s << values[i];
                return s.str();
              }());
            }
          } else {
            PutValue(body, fields[i], values[i]);
          }
        }
      }
      if (ascii) body += line.str() + "\n";
    }
  }
  std::ofstream(path, std::ios::binary) << h.str() << body;
}

class FrameReaderTest : public ::testing::Test {
 protected:
  FrameReaderTest() : dir_(fs::temp_directory_path() / ("gc-frame-reader-" + std::to_string(getpid()))) {
    fs::create_directories(dir_);
    manifest_.file = (dir_ / "frames.yaml").string();
    manifest_.intrinsics_source = "intrinsics: of scene.yaml";
    manifest_.width = kW;
    manifest_.height = kH;
    manifest_.fx = manifest_.fy = kF;
    manifest_.cx = kCx;
    manifest_.cy = kCy;
  }
  ~FrameReaderTest() override { fs::remove_all(dir_); }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  /** ReadFrame of `path` must throw an Error naming the file and containing every piece of `what`. */
  void ExpectError(const std::string& path, const std::vector<std::string>& what,
                   const FramesManifest* manifest = nullptr) {
    ManifestFrame frame;
    frame.cloud = path;
    try {
      ReadFrame(frame, manifest ? *manifest : manifest_);
      ADD_FAILURE() << "no error for " << path;
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(path + ": ", 0), 0U) << "the message starts with the file: " << msg;
      for (const std::string& w : what) EXPECT_NE(msg.find(w), std::string::npos) << "'" << w << "' in " << msg;
    }
  }

  fs::path dir_;
  FramesManifest manifest_;
};

TEST_F(FrameReaderTest, AGoodCloudReadsInBinaryAndAsciiAndGivesItsIntrinsics) {
  for (bool ascii : {false, true}) {
    const std::string path = Path(ascii ? "ascii.pcd" : "binary.pcd");
    WritePcd(path, kXyzRgba, ascii, Plane);
    const CloudFrame c = ReadCloudFile(path);
    EXPECT_EQ(c.images.depth_mm.size(), cv::Size(kW, kH));
    EXPECT_EQ(cv::countNonZero(c.images.depth_mm == 1000), kW * kH);
    EXPECT_EQ(c.images.bgr.at<cv::Vec3b>(3, 3), cv::Vec3b(0x80, 0x80, 0x80));
    EXPECT_TRUE(c.labels.empty());
    EXPECT_EQ(c.intrinsics.points, static_cast<size_t>(kW * kH));
    EXPECT_NEAR(c.intrinsics.fx, kF, 1e-3);
    EXPECT_NEAR(c.intrinsics.fy, kF, 1e-3);
    EXPECT_NEAR(c.intrinsics.cx, kCx, 1e-3);
    EXPECT_NEAR(c.intrinsics.cy, kCy, 1e-3);
    EXPECT_LT(c.intrinsics.rms_px, 0.01);
    ManifestFrame frame;
    frame.cloud = path;
    EXPECT_NO_THROW(ReadFrame(frame, manifest_));
  }
}

TEST_F(FrameReaderTest, LabelsAreReadWhenTheCloudHasThem) {
  const std::string path = Path("labelled.pcd");
  std::vector<Field> fields = {{"label", 'U', 4}, {"x", 'F', 4}, {"y", 'F', 4}, {"z", 'F', 4}, {"rgba", 'U', 4}};
  WritePcd(path, fields, false, [](int u, int v) {
    std::vector<double> p = Plane(u, v);
    p.insert(p.begin(), u < kW / 2 ? 1.0 : 21.0);
    return p;
  });
  const CloudFrame c = ReadCloudFile(path);
  ASSERT_EQ(c.labels.type(), CV_32SC1);
  EXPECT_EQ(c.labels.at<int32_t>(10, 3), 1);
  EXPECT_EQ(c.labels.at<int32_t>(10, kW - 3), 21);
  fields[0] = {"label", 'F', 4};
  WritePcd(path, fields, false, [](int u, int v) {
    std::vector<double> p = Plane(u, v);
    p.insert(p.begin(), 1.0);
    return p;
  });
  ExpectError(path, {"field label is TYPE F SIZE 4"});
}

TEST_F(FrameReaderTest, NoUsableDepthSaysWhy) {
  const std::string path = Path("depth.pcd");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  WritePcd(path, kXyzRgba, false, [&](int, int) { return std::vector<double>{nan, nan, nan, 0xFF808080U}; });
  ExpectError(path, {"no usable depth", "0 of 3072", "z = NaN"});
  WritePcd(path, kXyzRgba, false, [](int, int) { return std::vector<double>{0, 0, 0, 0xFF808080U}; });
  ExpectError(path, {"no usable depth", "z = 0"});
  WritePcd(path, kXyzRgba, true, [](int u, int v) {  // millimetres written as metres
    std::vector<double> p = Plane(u, v);
    for (int i = 0; i < 3; ++i) p[i] *= 1000.0;
    return p;
  });
  ExpectError(path, {"no usable depth", "65.5 m"});
  WritePcd(path, kXyzRgba, false, [](int u, int v) {
    std::vector<double> p = Plane(u, v);
    p[2] = -1.0;
    return p;
  });
  ExpectError(path, {"no usable depth", "z < 0"});
  WritePcd(path, kXyzRgba, false, [&](int u, int v) {  // 60 of 3072 points usable: below 100
    return u < 6 && v < 10 ? Plane(u, v) : std::vector<double>{nan, nan, nan, 0};
  });
  ExpectError(path, {"60 of 3072 points usable, at least 100 needed"});
}

TEST_F(FrameReaderTest, FieldsOfAnotherTypeOrSizeAreNamed) {
  const std::string path = Path("fields.pcd");
  WritePcd(path, {{"x", 'F', 8}, {"y", 'F', 8}, {"z", 'F', 8}, {"rgba", 'U', 4}}, false, Plane);
  ExpectError(path, {"field x is TYPE F SIZE 8 COUNT 1", "float32"});
  WritePcd(path, {{"x", 'F', 4}, {"y", 'F', 4}, {"z", 'F', 4}, {"rgba", 'U', 1}}, false, Plane);
  ExpectError(path, {"field rgba is TYPE U SIZE 1", "packed 4-byte"});
  WritePcd(path, {{"x", 'F', 4}, {"y", 'F', 4}, {"z", 'F', 4}, {"rgba", 'F', 4}}, false, Plane);
  ExpectError(path, {"field rgba is TYPE F SIZE 4"});
  WritePcd(path, {{"x", 'F', 4}, {"y", 'F', 4}, {"z", 'F', 4}, {"rgba", 'U', 4, 2}}, false, Plane);
  ExpectError(path, {"field rgba is TYPE U SIZE 4 COUNT 2"});
  WritePcd(path, {{"x", 'F', 4}, {"y", 'F', 4}, {"z", 'F', 4}}, false, Plane);
  ExpectError(path, {"needs the fields x y z rgba"});
  WritePcd(path, kXyzRgba, false, [](int u, int v) {
    std::vector<double> p = Plane(u, v);
    p[3] = 0;
    return p;
  });
  ExpectError(path, {"no colour"});
}

TEST_F(FrameReaderTest, NonNumericAsciiIsNamedWithItsLine) {
  const std::string path = Path("ascii.pcd");
  WritePcd(path, kXyzRgba, true, Plane, "abc");
  // 11 header lines, then point (u 5, v 2) is data line 2 * 64 + 5 + 1 = 134: file line 145.
  ExpectError(path, {"line 145", "'abc'", "(z)", "not a number"});
  WritePcd(path, kXyzRgba, true, Plane, "1.0 2");
  ExpectError(path, {"line 145", "5 values", "make 4"});
}

TEST_F(FrameReaderTest, IntrinsicsThatContradictTheCloudAreAnError) {
  const std::string path = Path("plane.pcd");
  WritePcd(path, kXyzRgba, false, Plane);
  FramesManifest m = manifest_;
  m.fx = m.fy = kF * 1.02;  // 2 %
  ExpectError(path, {"its x/y give intrinsics {fx: 52.50, fy: 52.50, cx: 31.50, cy: 23.50}",
                     "intrinsics: of scene.yaml", "fx 53.55"},
              &m);
  m = manifest_;
  m.cx = kCx + 3;
  ExpectError(path, {"cx: 31.50", "cx 34.50"}, &m);
  m = manifest_;
  m.fx *= 1.001;  // within the tolerance
  m.cy += 0.3;
  ManifestFrame frame;
  frame.cloud = path;
  EXPECT_NO_THROW(ReadFrame(frame, m));

  WritePcd(path, kXyzRgba, false, [](int u, int v) {  // x/y scrambled: not a projection
    std::vector<double> p = Plane(u, v);
    p[0] = std::sin(u * 12.9898 + v * 78.233);
    return p;
  });
  ExpectError(path, {"not a pinhole projection"});
}

TEST_F(FrameReaderTest, ATruncatedOrEmptyCloudIsUnreadable) {
  const std::string path = Path("short.pcd");
  WritePcd(path, kXyzRgba, false, Plane);
  fs::resize_file(path, fs::file_size(path) / 2);
  ExpectError(path, {"unreadable"});
  std::ofstream(path, std::ios::trunc) << "";
  ExpectError(path, {"unreadable"});
  WritePcd(path, kXyzRgba, true, Plane);
  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::ofstream(path, std::ios::trunc) << text.substr(0, text.find('\n', text.size() / 2) + 1);
  ExpectError(path, {"points of data, the header says 3072"});
}

TEST_F(FrameReaderTest, AHeaderThatPromisesTooMuchIsRefusedBeforePclReadsIt) {
  const std::string path = Path("huge.pcd");
  const std::string head = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgba\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n";
  // 65536 x 65537 wraps to 65536 in 32 bits: PCL's own check would pass and its copy overflow
  std::ofstream(path, std::ios::binary) << head << "WIDTH 65536\nHEIGHT 65537\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 65536\n"
                                        << "DATA binary\n" << std::string(1 << 20, '\0');
  ExpectError(path, {"header: WIDTH 65536 HEIGHT 65537", "at most 8192"});
  std::ofstream(path, std::ios::binary) << head << "WIDTH 64\nHEIGHT 48\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 200000000\n"
                                        << "DATA binary\n" << std::string(200, '\0');
  ExpectError(path, {"header: POINTS 200000000 is not WIDTH x HEIGHT = 3072"});
  std::ofstream(path, std::ios::binary) << head << "WIDTH 64x\nHEIGHT 48\nPOINTS 3072\nDATA binary\n";
  ExpectError(path, {"header: WIDTH '64x' is not a count"});
}

TEST_F(FrameReaderTest, AsciiBlankLinesAndNonIntegerLabelsAreNamed) {
  const std::string path = Path("ascii.pcd");
  WritePcd(path, kXyzRgba, true, Plane);
  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const size_t data = text.find("DATA ascii\n") + 11;
  std::ofstream(path, std::ios::trunc) << text.substr(0, data) << "  \r\n" << text.substr(data);
  ExpectError(path, {"line 12 holds only white space"});
  const std::vector<Field> labelled = {{"x", 'F', 4}, {"y", 'F', 4}, {"z", 'F', 4}, {"rgba", 'U', 4}, {"label", 'U', 4}};
  WritePcd(path, labelled, true, [](int u, int v) {
    std::vector<double> p = Plane(u, v);
    p.push_back(21);
    return p;
  });
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const size_t first = text.find(" 21\n");
  ASSERT_NE(first, std::string::npos);
  std::ofstream(path, std::ios::trunc) << text.substr(0, first) << " 2e1\n" << text.substr(first + 4);
  ExpectError(path, {"'2e1' in value 5 (label) is not an unsigned integer"});
}

}  // namespace
}  // namespace groundcell::perception
