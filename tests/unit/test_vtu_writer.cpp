// VTU frames, the .pvd series and atomic file replacement, read back with VTK's own reader.
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <Eigen/Eigenvalues>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/particle_store.hpp"
#include "io/atomic_file.hpp"
#include "io/pvd_series.hpp"
#include "io/vtu_writer.hpp"

namespace fs = std::filesystem;
using sph::Field;
using sph::Kind;
using sph::ParticleStore;
using sph::io::VtuCompression;

namespace {

class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device rd;
    dir_ = fs::temp_directory_path() /
           ("sph_io_" + std::string(info->name()) + "_" + std::to_string(::getpid()) + "_" +
            std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// No ".*.tmp" left behind by an atomic write.
bool hasTemporaries(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 4 && name.front() == '.' && name.ends_with(".tmp")) return true;
  }
  return false;
}

// Values with full mantissas, so an exact comparison proves nothing was rounded to float.
template <int D>
ParticleStore<D> makeStore(bool withEnergy) {
  ParticleStore<D> s;
  if (withEnergy) s.activate(Field::Energy);
  const Kind kinds[] = {Kind::Fluid, Kind::Fluid, Kind::Fluid, Kind::Wall, Kind::Wall, Kind::Dummy};
  std::int64_t id = 1000;
  for (int i = 0; i < 6; ++i) {
    std::array<double, D> pos{}, vel{};
    for (int d = 0; d < D; ++d) {
      pos[d] = 0.1 * i + d / 3.0 + 1e-13;
      vel[d] = -0.7 * i + (d + 1) / 7.0;
    }
    s.append(kinds[i], pos, vel, 0.01 + i / 9.0, 1000.0 + i / 11.0, id);
    id += 7 - 3 * i;  // not monotone: ids are not indices
  }
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    s.p()[i] = 123.456 * i - 1.0 / 3.0;
    if (withEnergy) s.e()[i] = 2.5e5 + i / 13.0;
  }
  return s;
}

vtkDataArray* arrayNamed(vtkUnstructuredGrid* grid, const char* name) {
  return grid->GetPointData()->GetArray(name);
}

void checkScalar(vtkUnstructuredGrid* grid, const char* name, const Eigen::ArrayXd& expected) {
  SCOPED_TRACE(name);
  vtkDataArray* a = arrayNamed(grid, name);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->GetDataType(), VTK_DOUBLE);
  ASSERT_EQ(a->GetNumberOfComponents(), 1);
  ASSERT_EQ(a->GetNumberOfTuples(), expected.size());
  for (Eigen::Index i = 0; i < expected.size(); ++i) EXPECT_EQ(a->GetComponent(i, 0), expected[i]);
}

template <int D>
void writeAndCheck(const fs::path& dir, bool withEnergy, VtuCompression compression) {
  SCOPED_TRACE(::testing::Message() << "D=" << D << " energy=" << withEnergy << " lz4="
                                    << (compression == VtuCompression::LZ4));
  const ParticleStore<D> s = makeStore<D>(withEnergy);
  const fs::path file = dir / "frame_000001.vtu";
  const double time_s = 0.1 + 1e-12;
  sph::io::writeVtu(s, file, time_s, compression);
  ASSERT_TRUE(fs::exists(file));
  EXPECT_FALSE(hasTemporaries(dir));

  // The XML header (before the raw appended block) shows the writer settings.
  const std::string text = readText(file);
  const std::string header = text.substr(0, text.find("<AppendedData"));
  EXPECT_NE(header.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_NE(header.find("type=\"Int32\" Name=\"connectivity\""), std::string::npos);
  EXPECT_NE(header.find("type=\"Int32\" Name=\"offsets\""), std::string::npos);
  EXPECT_NE(header.find("format=\"appended\""), std::string::npos);
  EXPECT_EQ(header.find("format=\"binary\""), std::string::npos);
  EXPECT_NE(text.find("encoding=\"raw\""), std::string::npos);
  EXPECT_EQ(header.find("vtkLZ4DataCompressor") != std::string::npos,
            compression == VtuCompression::LZ4);

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.string().c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  const Eigen::Index n = s.size();
  ASSERT_EQ(grid->GetNumberOfPoints(), n);
  ASSERT_EQ(grid->GetNumberOfCells(), n);
  for (Eigen::Index i = 0; i < n; ++i) {
    EXPECT_EQ(grid->GetCellType(i), VTK_VERTEX);
    vtkNew<vtkIdList> ids;
    grid->GetCellPoints(i, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 1);
    EXPECT_EQ(ids->GetId(0), i);
  }

  EXPECT_EQ(grid->GetPoints()->GetDataType(), VTK_DOUBLE);
  for (Eigen::Index i = 0; i < n; ++i) {
    double xyz[3];
    grid->GetPoint(i, xyz);
    for (int d = 0; d < 3; ++d) EXPECT_EQ(xyz[d], d < D ? s.x()[d][i] : 0.0) << "i=" << i;
  }

  vtkDataArray* v = arrayNamed(grid, "velocity");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->GetDataType(), VTK_DOUBLE);
  ASSERT_EQ(v->GetNumberOfComponents(), 3);
  ASSERT_EQ(v->GetNumberOfTuples(), n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(v->GetComponent(i, d), d < D ? s.v()[d][i] : 0.0) << "i=" << i;

  checkScalar(grid, "pressure", s.p());
  checkScalar(grid, "density", s.rho());
  checkScalar(grid, "mass", s.m());
  if (withEnergy)
    checkScalar(grid, "energy", s.e());
  else
    EXPECT_EQ(arrayNamed(grid, "energy"), nullptr);

  vtkDataArray* kind = arrayNamed(grid, "kind");
  ASSERT_NE(kind, nullptr);
  EXPECT_EQ(kind->GetDataType(), VTK_UNSIGNED_CHAR);
  ASSERT_EQ(kind->GetNumberOfComponents(), 1);
  const std::vector<double> expectedKind = {0, 0, 0, 1, 1, 2};
  for (Eigen::Index i = 0; i < n; ++i) EXPECT_EQ(kind->GetComponent(i, 0), expectedKind[i]);

  vtkDataArray* id = arrayNamed(grid, "id");
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(id->GetDataType(), VTK_TYPE_INT64);
  ASSERT_EQ(id->GetNumberOfComponents(), 1);
  for (Eigen::Index i = 0; i < n; ++i)
    EXPECT_EQ(static_cast<std::int64_t>(id->GetComponent(i, 0)), s.id[i]);

  EXPECT_EQ(grid->GetPointData()->GetNumberOfArrays(), withEnergy ? 7 : 6);

  vtkDataArray* t = grid->GetFieldData()->GetArray("TimeValue");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->GetDataType(), VTK_DOUBLE);
  ASSERT_EQ(t->GetNumberOfTuples(), 1);
  EXPECT_EQ(t->GetComponent(0, 0), time_s);
}

/// A frame's polymer stress under either form: tau_p with every component (c = I + tau_p / G
/// positive definite), carried as tau_p itself or as Psi = log c (by Eigen's iterative solver,
/// not the writer's); read back, polymer_stress is tau_p (the log form's to round-off: exp(log c)),
/// and first_normal_stress_difference its xx - yy.
template <int D>
void checkPolymerStress(const fs::path& dir, bool logForm) {
  SCOPED_TRACE(::testing::Message() << "D=" << D << (logForm ? " log-conformation" : " stress"));
  using Mat = Eigen::Matrix<double, D, D>;
  const double G = 0.2;  // Pa
  ParticleStore<D> s = makeStore<D>(false);
  const Field carried = logForm ? Field::LogConformation : Field::PolymerStress;
  s.activate(carried);
  std::vector<Mat> tauP;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    Mat c;  // diagonally dominant
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) c(a, b) = a == b ? 1.0 + 0.3 * i + 0.2 * a : 0.05 * (a + b) + 1.0 / 30.0;
    const Mat t = G * (c - Mat::Identity());
    tauP.push_back(t);
    Mat value = t;
    if (logForm) {
      Eigen::SelfAdjointEigenSolver<Mat> eig(Mat(Mat::Identity() + t / G));
      ASSERT_GT(eig.eigenvalues().minCoeff(), 0.0);
      value = eig.eigenvectors() * eig.eigenvalues().array().log().matrix().asDiagonal() * eig.eigenvectors().transpose();
    }
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b) s.columns(carried)[sph::symIndex<D>(a, b)][i] = value(a, b);
  }
  const fs::path file = dir / "polymer.vtu";
  sph::io::FrameView<D> frame = sph::io::frameView(s);
  if (logForm) {
    EXPECT_THROW(sph::io::writeVtu(frame, file, 0.0), std::invalid_argument);  // no G, no tau_p
    frame.polymerModulus_Pa = G;
  }
  sph::io::writeVtu(frame, file, 0.0);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  vtkDataArray* t = arrayNamed(grid, "polymer_stress");
  vtkDataArray* n1 = arrayNamed(grid, "first_normal_stress_difference");
  ASSERT_NE(t, nullptr);
  ASSERT_NE(n1, nullptr);
  ASSERT_EQ(t->GetNumberOfComponents(), 6);
  EXPECT_EQ(arrayNamed(grid, "log_conformation") != nullptr, logForm);
  const int pairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};  // VTK's order
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const double scale = tauP[i].cwiseAbs().maxCoeff();
    for (int k = 0; k < 6; ++k) {
      const int a = pairs[k][0], b = pairs[k][1];
      const double expected = a < D && b < D ? tauP[i](a, b) : 0.0;
      // The log form's to 1e-14 of G |c|: a few tens of ulps of c = exp(log c), times G.
      if (logForm) EXPECT_NEAR(t->GetComponent(i, k), expected, 1e-14 * (G + scale)) << "particle " << i << " component " << k;
      else EXPECT_EQ(t->GetComponent(i, k), expected);
    }
    EXPECT_EQ(n1->GetComponent(i, 0), t->GetComponent(i, 0) - t->GetComponent(i, 1));
  }
}

}  // namespace

TEST_F(IoTest, Vtu2dLz4WithEnergy) { writeAndCheck<2>(dir_, true, VtuCompression::LZ4); }
TEST_F(IoTest, Vtu2dUncompressedNoEnergy) { writeAndCheck<2>(dir_, false, VtuCompression::None); }
TEST_F(IoTest, Vtu3dLz4NoEnergy) { writeAndCheck<3>(dir_, false, VtuCompression::LZ4); }
TEST_F(IoTest, Vtu3dUncompressedWithEnergy) { writeAndCheck<3>(dir_, true, VtuCompression::None); }
TEST_F(IoTest, VtuPolymerStressOfEitherForm) {
  for (const bool logForm : {false, true}) {
    checkPolymerStress<2>(dir_, logForm);
    checkPolymerStress<3>(dir_, logForm);
  }
}

TEST_F(IoTest, VtuOverwritesExistingFrame) {
  const fs::path file = dir_ / "f.vtu";
  ParticleStore<2> s = makeStore<2>(false);
  sph::io::writeVtu(s, file, 0.0);
  s.p().setConstant(42.0);
  sph::io::writeVtu(s, file, 1.0);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.string().c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetPointData()->GetArray("pressure")->GetComponent(0, 0), 42.0);
  EXPECT_FALSE(hasTemporaries(dir_));
}

TEST_F(IoTest, VtuIntoMissingFolderThrowsNamingTheFile) {
  const fs::path file = dir_ / "no_such_folder" / "f.vtu";
  try {
    sph::io::writeVtu(makeStore<3>(true), file, 0.0);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file.parent_path()));
}

// The writer itself fails (its temporary path is taken by a folder) while a rename would
// succeed: vtkXMLWriter::Write() returns 1 here, so only the error code shows the failure.
TEST_F(IoTest, VtuWriterFailureIsNotRenamedIntoPlace) {
  const fs::path file = dir_ / "f.vtu";
  fs::create_directory(sph::io::temporaryPathFor(file));
  try {
    sph::io::writeVtu(makeStore<2>(false), file, 0.0);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(hasTemporaries(dir_));
}

TEST_F(IoTest, PvdListsEveryFrameWithFullPrecisionTimes) {
  const fs::path pvd = dir_ / "run.pvd";
  sph::io::PvdSeries series(pvd);
  const std::vector<double> times = {1e-6, 1e-6 + 1e-12, 0.05};
  const std::vector<std::string> files = {"frames/x_000001.vtu", "frames/x_000002.vtu",
                                          "frames/a&b <\"c\">.vtu"};
  for (std::size_t k = 0; k < times.size(); ++k) series.add(times[k], files[k]);
  EXPECT_EQ(series.size(), 3u);
  EXPECT_FALSE(hasTemporaries(dir_));

  const std::string text = readText(pvd);
  EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n", 0), 0u);
  EXPECT_NE(text.find("<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" "
                      "header_type=\"UInt64\">"),
            std::string::npos);
  EXPECT_NE(text.find("file=\"frames/a&amp;b &lt;&quot;c&quot;&gt;.vtu\""), std::string::npos);
  std::istringstream lines(text);
  int dataSets = 0;
  for (std::string line; std::getline(lines, line);)
    if (line.find("<DataSet ") != std::string::npos) ++dataSets;
  EXPECT_EQ(dataSets, 3);

  // A real XML parser must accept it, and every time must read back as the same double.
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(pvd.string().c_str());
  ASSERT_EQ(parser->Parse(), 1);
  vtkXMLDataElement* root = parser->GetRootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  ASSERT_EQ(root->GetNumberOfNestedElements(), 1);
  vtkXMLDataElement* collection = root->GetNestedElement(0);
  EXPECT_STREQ(collection->GetName(), "Collection");
  ASSERT_EQ(collection->GetNumberOfNestedElements(), 3);
  for (int k = 0; k < 3; ++k) {
    vtkXMLDataElement* ds = collection->GetNestedElement(k);
    EXPECT_STREQ(ds->GetName(), "DataSet");
    ASSERT_NE(ds->GetAttribute("timestep"), nullptr);
    EXPECT_EQ(std::stod(ds->GetAttribute("timestep")), times[k]);
    EXPECT_EQ(std::string(ds->GetAttribute("file")), files[k]);
    EXPECT_STREQ(ds->GetAttribute("part"), "0");
  }
  EXPECT_NE(std::stod(collection->GetNestedElement(0)->GetAttribute("timestep")),
            std::stod(collection->GetNestedElement(1)->GetAttribute("timestep")));
}

TEST_F(IoTest, WriteFileAtomicallyWritesContent) {
  const fs::path file = dir_ / "a.txt";
  sph::io::writeFileAtomically(file, "first");
  sph::io::writeFileAtomically(file, std::string("second\0with nul", 15));
  EXPECT_EQ(readText(file), std::string("second\0with nul", 15));
  EXPECT_FALSE(hasTemporaries(dir_));
  EXPECT_EQ(sph::io::temporaryPathFor(file).parent_path(), dir_);
}

TEST_F(IoTest, ThrowingWriterLeavesTargetUntouched) {
  const fs::path file = dir_ / "keep.txt";
  sph::io::writeFileAtomically(file, "original");
  struct WriterFailed {};
  EXPECT_THROW(sph::io::replaceFileAtomically(file,
                                              [](const fs::path& tmp) {
                                                std::ofstream(tmp) << "half a fi";
                                                throw WriterFailed{};
                                              }),
               WriterFailed);
  EXPECT_EQ(readText(file), "original");
  EXPECT_FALSE(fs::exists(sph::io::temporaryPathFor(file)));
  EXPECT_FALSE(hasTemporaries(dir_));
}

TEST_F(IoTest, WriterThatCreatesNothingIsAnError) {
  const fs::path file = dir_ / "never.txt";
  EXPECT_THROW(sph::io::replaceFileAtomically(file, [](const fs::path&) {}), std::runtime_error);
  EXPECT_FALSE(fs::exists(file));
}

TEST_F(IoTest, WriteIntoMissingFolderThrowsNamingThePath) {
  const fs::path file = dir_ / "missing" / "out.pvd";
  try {
    sph::io::writeFileAtomically(file, "x");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
}
