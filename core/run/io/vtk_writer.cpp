#include "core/run/io/vtk_writer.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <cerrno>
#include <sstream>
#include <stdexcept>

#include "core/run/io/atomic_file.hpp"

namespace geosph {

namespace {
template <int D>
void add_vectors(vtkPolyData* pd, const char* name, const std::vector<Vec<D>>& v) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) {
    double t[3] = {0, 0, 0};
    for (int d = 0; d < D; ++d) t[d] = v[i][d];
    a->SetTuple(static_cast<vtkIdType>(i), t);
  }
  pd->GetPointData()->AddArray(a);
}
void add_scalars(vtkPolyData* pd, const std::string& name, const std::vector<double>& v) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), v[i]);
  pd->GetPointData()->AddArray(a);
}
}  // namespace

template <int D>
void write_vtp(const std::string& path, const ParticleSet<D>& layer, const std::string& run_id) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(layer.size()));
  vtkNew<vtkCellArray> verts;
  for (std::size_t i = 0; i < layer.size(); ++i) {
    double t[3] = {0, 0, 0};
    for (int d = 0; d < D; ++d) t[d] = layer.x[i][d];
    pts->SetPoint(static_cast<vtkIdType>(i), t);
    const vtkIdType id = static_cast<vtkIdType>(i);
    verts->InsertNextCell(1, &id);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  add_vectors<D>(pd, "velocity", layer.v);
  add_scalars(pd, "pressure", layer.p);
  add_scalars(pd, "density", layer.rho);
  add_scalars(pd, "mass", layer.m);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("id");
  ids->SetNumberOfTuples(static_cast<vtkIdType>(layer.size()));
  for (std::size_t i = 0; i < layer.size(); ++i)
    ids->SetValue(static_cast<vtkIdType>(i), layer.id[i]);
  pd->GetPointData()->AddArray(ids);
  for (const auto& [name, f] : layer.scalars()) add_scalars(pd, name, f);
  for (const auto& [name, f] : layer.vectors()) add_vectors<D>(pd, name.c_str(), f);
  for (const auto& [name, f] : layer.tensors()) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfComponents(9);
    a->SetNumberOfTuples(static_cast<vtkIdType>(f.size()));
    for (std::size_t i = 0; i < f.size(); ++i) {
      double t[9];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) t[3 * r + c] = f[i](r, c);
      a->SetTuple(static_cast<vtkIdType>(i), t);
    }
    pd->GetPointData()->AddArray(a);
  }
  if (!run_id.empty()) {
    vtkNew<vtkStringArray> run;
    run->SetName("run_id");
    run->InsertNextValue(run_id);
    pd->GetFieldData()->AddArray(run);
  }
  vtkObject::GlobalWarningDisplayOff();  // a failed write is reported once, below
  vtkNew<vtkXMLPolyDataWriter> w;
  const std::string tmp = temporary_name(path);
  w->SetFileName(tmp.c_str());
  w->SetInputData(pd);
  w->SetDataModeToBinary();
  errno = 0;
  if (w->Write() != 1 || w->GetErrorCode() != 0) discard_failed_write(tmp, "cannot write " + tmp);
  commit_file(path);
}

void PvdCollection::write() const {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n";
  if (!run_id_.empty()) os << "<!-- geosph run " << run_id_ << " -->\n";
  os << "<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  os.precision(10);
  for (const auto& e : entries_)
    os << "    <DataSet timestep=\"" << e.time << "\" part=\"" << e.part << "\" file=\"" << e.file
       << "\"/>\n";
  os << "  </Collection>\n</VTKFile>\n";
  write_text_atomically(path_, os.str());
}

template void write_vtp<2>(const std::string&, const ParticleSet<2>&, const std::string&);
template void write_vtp<3>(const std::string&, const ParticleSet<3>&, const std::string&);

}  // namespace geosph
