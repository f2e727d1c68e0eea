#include "io/vtu_writer.hpp"

#include <fmt/core.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkLongArray.h>
#include <vtkPoints.h>
#include <vtkSOADataArrayTemplate.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "engine/laws/log_conformation.hpp"
#include "io/atomic_file.hpp"

namespace sph::io {

namespace {

// Zero-copy views: VTK's array API is non-const, but the writer only reads, and save = 1 keeps
// VTK from ever freeing (or reallocating) the caller's buffer. Whole-array copies would add
// ~60 bytes a particle to the peak memory of a run while a frame is written.
vtkNew<vtkDoubleArray> scalarView(const char* name, const double* a, Eigen::Index n) {
  vtkNew<vtkDoubleArray> arr;
  arr->SetName(name);
  arr->SetNumberOfComponents(1);
  arr->SetArray(const_cast<double*>(a), n, 1);
  return arr;
}

// SoA components as VTK's xyz vectors, in place; in 2D z is `zeros`.
template <int D>
vtkNew<vtkSOADataArrayTemplate<double>> vectorView(const char* name, const std::array<const double*, D>& a,
                                                   const double* zeros, Eigen::Index n) {
  vtkNew<vtkSOADataArrayTemplate<double>> arr;
  if (name) arr->SetName(name);
  arr->SetNumberOfComponents(3);
  for (int d = 0; d < 3; ++d)
    arr->SetArray(d, const_cast<double*>(d < D ? a[d] : zeros), n, /*updateMaxId=*/d == 0, /*save=*/true);
  return arr;
}

// VTK's 6 components of a symmetric tensor: xx yy zz xy yz xz.
constexpr int kVtkTensorPairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};

// A packed symmetric tensor (fields.hpp symIndex) as VTK's 6 components, in place; in 2D the z
// components are `zeros`.
template <int D>
vtkNew<vtkSOADataArrayTemplate<double>> symTensorView(const char* name,
                                                      const std::array<const double*, kMaxComponents>& a,
                                                      const double* zeros, Eigen::Index n) {
  vtkNew<vtkSOADataArrayTemplate<double>> arr;
  arr->SetName(name);
  arr->SetNumberOfComponents(6);
  for (int k = 0; k < 6; ++k) {
    const int a0 = kVtkTensorPairs[k][0], b0 = kVtkTensorPairs[k][1];
    const double* comp = (a0 < D && b0 < D) ? a[static_cast<std::size_t>(symIndex<D>(a0, b0))] : zeros;
    arr->SetArray(k, const_cast<double*>(comp), n, /*updateMaxId=*/k == 0, /*save=*/true);
  }
  return arr;
}

// Collects the writer's error messages for the exception (and keeps them off stderr).
struct VtkErrorCollector {
  std::string text;

  static void collect(vtkObject*, unsigned long, void* clientData, void* callData) {
    auto* self = static_cast<VtkErrorCollector*>(clientData);
    std::string_view msg = callData ? static_cast<const char*>(callData) : "";
    // Keep the first line after VTK's "ERROR: In <source>, line N\n<Class> (0x...): " prefix;
    // pipeline errors go on to dump a whole vtkInformation.
    if (const auto p = msg.find("): "); p != std::string_view::npos) msg.remove_prefix(p + 3);
    msg = msg.substr(0, msg.find('\n'));
    while (!msg.empty() && msg.back() == ' ') msg.remove_suffix(1);
    if (!self->text.empty()) self->text += "; ";
    self->text += msg;
  }

  std::string reason(unsigned long errorCode) const {
    if (!text.empty()) return text;
    // Codes below FirstVTKErrorCode are errno values (vtkErrorCode::GetLastSystemError).
    if (errorCode > 0 && errorCode < vtkErrorCode::FirstVTKErrorCode)
      return std::generic_category().message(static_cast<int>(errorCode));
    return fmt::format("VTK error code {}", errorCode);
  }
};

template <int D>
vtkNew<vtkUnstructuredGrid> buildGrid(const FrameView<D>& frame, double time_s,
                                      const std::vector<std::uint8_t>& healthFlag,
                                      const std::vector<double>& zeros) {
  const Eigen::Index n = frame.size;
  // 32-bit cell storage is enough for one vertex per particle and halves the cell arrays.
  if (n >= std::numeric_limits<std::int32_t>::max())
    throw std::runtime_error(fmt::format("writeVtu: {} particles exceed the 32-bit cell ids", n));

  vtkNew<vtkUnstructuredGrid> grid;

  vtkNew<vtkPoints> points;
  std::array<const double*, D> x;
  std::copy_n(frame.columns[static_cast<int>(Field::Position)].begin(), D, x.begin());
  points->SetData(vectorView<D>(nullptr, x, zeros.data(), n));
  grid->SetPoints(points);

  vtkNew<vtkTypeInt32Array> offsets, connectivity;
  offsets->SetNumberOfTuples(n + 1);
  connectivity->SetNumberOfTuples(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    offsets->SetValue(i, static_cast<std::int32_t>(i));
    connectivity->SetValue(i, static_cast<std::int32_t>(i));
  }
  offsets->SetValue(n, static_cast<std::int32_t>(n));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(VTK_VERTEX, cells);

  vtkPointData* pd = grid->GetPointData();
  for (const FieldInfo& f : kFields) {
    if (f.field == Field::Position || !frame.has(f.field)) continue;  // the points; or not in this frame
    const auto& c = frame.columns[static_cast<int>(f.field)];
    const std::string name(f.name);
    switch (f.shape) {
      case Shape::Scalar: pd->AddArray(scalarView(name.c_str(), c[0], n)); break;
      case Shape::Vector: {
        std::array<const double*, D> comps;
        std::copy_n(c.begin(), D, comps.begin());
        pd->AddArray(vectorView<D>(name.c_str(), comps, zeros.data(), n));
        break;
      }
      case Shape::SymTensor: pd->AddArray(symTensorView<D>(name.c_str(), c, zeros.data(), n)); break;
    }
  }

  // A frame that carries the log-conformation Psi instead of tau_p gets tau_p under the plain
  // form's name, so that what reads polymer_stress reads either form.
  vtkNew<vtkDoubleArray> derivedTauP;
  const bool logConformation = frame.has(Field::LogConformation) && !frame.has(Field::PolymerStress);
  if (logConformation) {
    if (!(frame.polymerModulus_Pa > 0.0))
      throw std::invalid_argument("writeVtu: a frame with the log-conformation needs its polymer modulus");
    const auto& psi = frame.columns[static_cast<int>(Field::LogConformation)];
    derivedTauP->SetName("polymer_stress");
    derivedTauP->SetNumberOfComponents(6);
    derivedTauP->SetNumberOfTuples(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Matrix<double, D, D> tauP =
          polymerStressOfLogConformation<D>(symmetricAt<D>(psi, i), frame.polymerModulus_Pa);
      for (int k = 0; k < 6; ++k) {
        const int a = kVtkTensorPairs[k][0], b = kVtkTensorPairs[k][1];
        derivedTauP->SetComponent(i, k, a < D && b < D ? tauP(a, b) : 0.0);
      }
    }
    pd->AddArray(derivedTauP);
  }

  if (frame.has(Field::PolymerStress) || logConformation) {
    // The polymer's first normal stress difference N1 = tau_p,xx - tau_p,yy (Pa), the quantity a
    // rheometer reads; its own array (a copy) so ParaView can colour by it without a Calculator.
    const auto& tp = frame.columns[static_cast<int>(Field::PolymerStress)];
    vtkNew<vtkDoubleArray> n1;
    n1->SetName("first_normal_stress_difference");
    n1->SetNumberOfTuples(n);
    if (logConformation) {
      for (Eigen::Index i = 0; i < n; ++i) n1->SetValue(i, derivedTauP->GetComponent(i, 0) - derivedTauP->GetComponent(i, 1));
    } else {
      for (Eigen::Index i = 0; i < n; ++i)
        n1->SetValue(i, tp[static_cast<std::size_t>(symIndex<D>(0, 0))][i] - tp[static_cast<std::size_t>(symIndex<D>(1, 1))][i]);
    }
    pd->AddArray(n1);
  }

  // Kind is a one-byte enum: its bytes are the uint8 values (char types may alias any object).
  static_assert(sizeof(Kind) == 1);
  vtkNew<vtkUnsignedCharArray> kind;
  kind->SetName("kind");
  kind->SetArray(reinterpret_cast<unsigned char*>(const_cast<Kind*>(frame.kind)), n, 1);
  pd->AddArray(kind);

  if (!healthFlag.empty()) {
    if (static_cast<Eigen::Index>(healthFlag.size()) != n)
      throw std::invalid_argument("writeVtu: health_flag must have one entry per particle");
    vtkNew<vtkUnsignedCharArray> flag;
    flag->SetName("health_flag");
    flag->SetArray(const_cast<std::uint8_t*>(healthFlag.data()), n, 1);
    pd->AddArray(flag);
  }

  // Viewed as VTK's array of the same type (std::int64_t is long here, not VTK's long long);
  // the file says Int64 either way.
  using IdArray = std::conditional_t<std::is_same_v<std::int64_t, long>, vtkLongArray, vtkTypeInt64Array>;
  vtkNew<IdArray> id;
  id->SetName("id");
  id->SetArray(const_cast<std::int64_t*>(frame.id), n, 1);
  pd->AddArray(id);

  // ParaView reads "TimeValue" field data as the dataset's time.
  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->SetNumberOfTuples(1);
  time->SetValue(0, time_s);
  grid->GetFieldData()->AddArray(time);
  return grid;
}

}  // namespace

template <int D>
FrameView<D> frameView(const ParticleStore<D>& store) {
  // A frame shows each particle once: a halo particle belongs to another domain's piece.
  if (store.nHalo != 0)
    throw std::invalid_argument("a frame is written without a halo (the store holds " + std::to_string(store.nHalo) +
                                " halo particles)");
  const Eigen::Index n = store.size();
  assert(static_cast<Eigen::Index>(store.kind.size()) == n && static_cast<Eigen::Index>(store.id.size()) == n);
  FrameView<D> f;
  f.size = n;
  for (const FieldInfo& info : kFields) {
    if (!info.vtu || !store.isActive(info.field)) continue;
    const auto arrays = store.columns(info.field);
    for (std::size_t k = 0; k < arrays.size(); ++k) {
      assert(arrays[k].size() == n);
      f.columns[static_cast<int>(info.field)][k] = arrays[k].data();
    }
  }
  f.kind = store.kind.data();
  f.id = store.id.data();
  return f;
}

template <int D>
void FrameCopy<D>::assign(const ParticleStore<D>& store) {
  // Eigen and std::vector assignment reuse the buffers when the size is unchanged.
  for (const FieldInfo& info : kFields) {
    auto& copy = columns[static_cast<int>(info.field)];
    if (!info.vtu || !store.isActive(info.field)) {
      for (auto& a : copy) a.resize(0);
      continue;
    }
    const auto arrays = store.columns(info.field);
    for (std::size_t k = 0; k < arrays.size(); ++k) copy[k] = arrays[k];
  }
  kind = store.kind;
  id = store.id;
}

template <int D>
FrameView<D> FrameCopy<D>::view() const {
  FrameView<D> f;
  f.size = static_cast<Eigen::Index>(id.size());
  for (int field = 0; field < kFieldCount; ++field)
    for (int k = 0; k < kMaxComponents; ++k)
      if (columns[field][k].size() > 0) f.columns[field][k] = columns[field][k].data();
  f.kind = kind.data();
  f.id = id.data();
  return f;
}

template <int D>
void writeVtu(const FrameView<D>& frame, const std::filesystem::path& file, double time_s,
              VtuCompression compression, const std::vector<std::uint8_t>& healthFlag) {
  const std::vector<double> zeros(D < 3 ? static_cast<std::size_t>(frame.size) : 0, 0.0);  // z in 2D
  vtkNew<vtkUnstructuredGrid> grid = buildGrid(frame, time_s, healthFlag, zeros);

  replaceFileAtomically(file, [&](const std::filesystem::path& tmp) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(grid);
    writer->SetFileName(tmp.string().c_str());
    // Appended raw + LZ4: about as fast as uncompressed; base64 and zlib are many times slower.
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetHeaderTypeToUInt64();
    writer->SetIdTypeToInt32();
    if (compression == VtuCompression::LZ4)
      writer->SetCompressorTypeToLZ4();
    else
      writer->SetCompressorTypeToNone();
    VtkErrorCollector errors, pipelineErrors;
    vtkNew<vtkCallbackCommand> onError, onPipelineError;
    onError->SetCallback(&VtkErrorCollector::collect);
    onError->SetClientData(&errors);
    onPipelineError->SetCallback(&VtkErrorCollector::collect);
    onPipelineError->SetClientData(&pipelineErrors);
    writer->AddObserver(vtkCommand::ErrorEvent, onError);
    writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, onPipelineError);
    // Write() returns 1 even when the file could not be opened; the error code tells.
    const int ok = writer->Write();
    if (ok != 1 || writer->GetErrorCode() != vtkErrorCode::NoError || !errors.text.empty()) {
      // The pipeline only repeats "writer failed"; the writer's own message says why.
      const std::string reason = !errors.text.empty() ? errors.text
                                                      : pipelineErrors.reason(writer->GetErrorCode());
      throw std::runtime_error(fmt::format("cannot write '{}': VTK writer failed on '{}': {}",
                                           file.string(), tmp.string(), reason));
    }
  });
}

template FrameView<2> frameView<2>(const ParticleStore<2>&);
template FrameView<3> frameView<3>(const ParticleStore<3>&);
template struct FrameCopy<2>;
template struct FrameCopy<3>;
template void writeVtu<2>(const FrameView<2>&, const std::filesystem::path&, double,
                          VtuCompression, const std::vector<std::uint8_t>&);
template void writeVtu<3>(const FrameView<3>&, const std::filesystem::path&, double,
                          VtuCompression, const std::vector<std::uint8_t>&);

}  // namespace sph::io
