#pragma once
// How an output step's group of a result file is laid out (docs/results.md, "HDF5 layout"): the
// fixed-length text attributes, the extendible tables, each field with its XDMF attribute
// (scalars, vectors with their padded copies, row-major tensors), the fragment table and broken
// bonds of the packages' bonds, the FE parts, and the adapters through which the packages hand
// their outputs over (PackageOutputs). Included by the result writer only (result_writer.cpp).

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "shard/core/extent_units.hpp"
#include "shard/damage/fragments.hpp"
#include "shard/io/hdf5_support.hpp"
#include "shard/io/result_format.hpp"
#include "shard/io/result_writer.hpp"
#include "shard/io/xdmf_sidecar.hpp"
#include "shard/physics/physics_package.hpp"

namespace shard::result_writing {

namespace fmt = result_format;

/// Every dataset of a result carries HDF5's Fletcher32 checksum (docs/results.md, "Integrity").
inline constexpr hdf5::Checksum kChecksum = hdf5::Checksum::fletcher32;
/// Half the entries of a chunk index node (H5Pset_istore_k).
inline constexpr unsigned kChunkIndexK = 4;

/// String attributes of a result: fixed-length, so their bytes are inside the object header
/// and covered by its checksum (variable-length strings live in the unchecked global heap).
inline void write_text(hid_t object, const std::string& name, std::string_view value) {
  hdf5::write_attribute(object, name, value, hdf5::StringStorage::fixed);
}
inline void write_text(hid_t object, const std::string& name, std::span<const std::string> values) {
  hdf5::write_attribute(object, name, values, hdf5::StringStorage::fixed);
}

/// An empty extendible dataset of shape (0, columns...) with unlimited rows, chunked by rows.
inline hdf5::Handle create_table(hid_t file, const char* name, hid_t type,
                                 std::span<const hsize_t> row_shape) {
  std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED}, chunk{64};
  for (hsize_t d : row_shape) {
    dims.push_back(d);
    max_dims.push_back(d);
    chunk.push_back(d);
  }
  const int rank = static_cast<int>(dims.size());
  hdf5::Handle space = hdf5::checked(H5Screate_simple(rank, dims.data(), max_dims.data()), H5Sclose,
                                     "HDF5: cannot create a dataspace");
  hdf5::Handle properties = hdf5::checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose,
                                          "HDF5: cannot create dataset properties");
  hdf5::check(H5Pset_chunk(properties.get(), rank, chunk.data()), "HDF5: cannot set chunks");
  hdf5::check(H5Pset_fletcher32(properties.get()), "HDF5: cannot set the Fletcher32 checksum");
  return hdf5::checked(
      H5Dcreate2(file, name, type, space.get(), H5P_DEFAULT, properties.get(), H5P_DEFAULT),
      H5Dclose, std::string("HDF5: cannot create dataset ") + name);
}

/// Grows an extendible table by one row and writes `row` into it.
inline void append_row(hid_t dataset, hid_t memory_type, const void* row, const std::string& what) {
  std::vector<hsize_t> dims = hdf5::dataset_shape(dataset);
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = dims[0];
  count[0] = 1;
  dims[0] += 1;
  hdf5::check(H5Dset_extent(dataset, dims.data()), "HDF5: cannot extend " + what);
  hdf5::Handle file_space =
      hdf5::checked(H5Dget_space(dataset), H5Sclose, "HDF5: cannot get the space of " + what);
  hdf5::check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr,
                                  count.data(), nullptr),
              "HDF5: cannot select a row of " + what);
  hdf5::Handle memory_space =
      hdf5::checked(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr),
                    H5Sclose, "HDF5: cannot create a dataspace");
  hdf5::check(
      H5Dwrite(dataset, memory_type, memory_space.get(), file_space.get(), H5P_DEFAULT, row),
      "HDF5: cannot write a row of " + what);
}

/// "2024-05-01T12:34:56Z".
inline std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

inline void write_field_attributes(hid_t dataset, const FieldInfo& info) {
  write_text(dataset, fmt::kUnitAttribute, info.unit);
  write_text(dataset, fmt::kSymbolAttribute, info.symbol);
  write_text(dataset, fmt::kDescriptionAttribute, info.description);
  write_text(dataset, fmt::kRankAttribute, fmt::rank_name(info.rank));
}

inline std::string display_name(const FieldInfo& info) {
  return std::string(info.name) + " [" + std::string(info.unit) + "]";
}

template <class>
inline constexpr bool kUnsupportedField = false;

template <class T>
constexpr bool is_eigen() {
  if constexpr (std::is_arithmetic_v<T>) {
    return false;
  } else {
    return std::is_base_of_v<Eigen::MatrixBase<T>, T>;
  }
}
template <class T>
inline constexpr bool kIsEigen = is_eigen<T>();

/// A vector field: (n, Dim), plus the padded (n, 3) copy NAME3 (a hard link in 3D) that the
/// XDMF sidecar shows as a Vector; the position's copy is also the XDMF geometry.
template <int Dim, class T>
void write_vector(hid_t group, const std::string& group_path, const FieldInfo& info,
                  const std::vector<T>& array, XdmfGrid& grid) {
  static_assert(T::RowsAtCompileTime == Dim && T::ColsAtCompileTime == 1);
  const std::string name(info.name);
  const std::size_t n = array.size();
  const hsize_t rows = n;
  std::vector<double> values(n * Dim);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d)
      values[i * Dim + d] = array[i](d);
  const std::array<hsize_t, 2> dims{rows, static_cast<hsize_t>(Dim)};
  hdf5::Handle dataset = hdf5::write_dataset(group, name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, dims,
                                             values.data(), kChecksum);
  write_field_attributes(dataset.get(), info);

  const std::string padded = fmt::padded_vector_name(info.name);
  if constexpr (Dim == 3) {
    hdf5::check(
        H5Lcreate_hard(group, name.c_str(), group, padded.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        "HDF5: cannot link " + padded);
  } else {
    std::vector<double> values3(n * 3, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < Dim; ++d)
        values3[i * 3 + d] = array[i](d);
    const std::array<hsize_t, 2> dims3{rows, 3};
    hdf5::Handle copy = hdf5::write_dataset(group, padded, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, dims3,
                                            values3.data(), kChecksum);
    write_text(copy.get(), fmt::kUnitAttribute, info.unit);
    write_text(copy.get(), fmt::kDescriptionAttribute,
               name + " padded to three components with zeros (for XDMF)");
  }
  const XdmfDataItem item{group_path + "/" + padded, {n, 3}, false, 8};
  if (info.name == fields::position.name) grid.geometry = item;
  grid.attributes.push_back({display_name(info), "Vector", item});
}

/// A tensor field: (n, Dim, Dim) row-major, so value (i, r, c) is component (r, c). Eigen stores
/// column-major, so the copy goes element by element rather than as the raw buffer. ParaView
/// sees a 3D tensor as Tensor (9 components XX XY XZ YX ...), a 2D one as a 4-component Matrix
/// (XX XY YX YY) and a 1D one as a Scalar: XDMF views the same (n, Dim, Dim) data flat.
template <int Dim, class T>
void write_tensor(hid_t group, const std::string& group_path, const FieldInfo& info,
                  const std::vector<T>& array, XdmfGrid& grid) {
  static_assert(T::RowsAtCompileTime == Dim && T::ColsAtCompileTime == Dim);
  const std::string name(info.name);
  const std::size_t n = array.size();
  std::vector<double> values(n * Dim * Dim);
  for (std::size_t i = 0; i < n; ++i)
    for (int r = 0; r < Dim; ++r)
      for (int c = 0; c < Dim; ++c)
        values[(i * Dim + r) * Dim + c] = array[i](r, c);
  const std::array<hsize_t, 3> dims{n, static_cast<hsize_t>(Dim), static_cast<hsize_t>(Dim)};
  hdf5::Handle dataset = hdf5::write_dataset(group, name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, dims,
                                             values.data(), kChecksum);
  write_field_attributes(dataset.get(), info);
  const std::string_view type = Dim == 3 ? "Tensor" : (Dim == 2 ? "Matrix" : "Scalar");
  std::vector<std::size_t> view{n};
  if constexpr (Dim > 1) view.push_back(static_cast<std::size_t>(Dim * Dim));
  grid.attributes.push_back({display_name(info), type, {group_path + "/" + name, view, false, 8}});
}

/// Writes one field into the step group and adds its XDMF attribute (and, for the position, the
/// geometry) to `grid`: scalars as (n), vectors and tensors as above; see docs/results.md.
/// The declared (3D) unit is taken in the model's dimension (core/extent_units.hpp: a 2D mass is
/// kg per metre of thickness).
template <int Dim, class T>
void write_field(hid_t group, const std::string& group_path, const FieldInfo& declared,
                 const std::vector<T>& array, XdmfGrid& grid) {
  FieldInfo info = declared;
  info.unit = unit_in_dimension(declared.unit, Dim);
  const std::string name(info.name);
  const std::string path = group_path + "/" + name;
  const std::size_t n = array.size();
  const hsize_t rows = n;
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::int32_t> ||
                std::is_same_v<T, std::int64_t>) {
    const std::array<hsize_t, 1> dims{rows};
    constexpr bool is_double = std::is_same_v<T, double>;
    constexpr bool is_int32 = std::is_same_v<T, std::int32_t>;
    const hid_t memory_type =
        is_double ? H5T_NATIVE_DOUBLE : (is_int32 ? H5T_NATIVE_INT32 : H5T_NATIVE_INT64);
    const hid_t file_type = is_double ? H5T_IEEE_F64LE : (is_int32 ? H5T_STD_I32LE : H5T_STD_I64LE);
    hdf5::Handle dataset =
        hdf5::write_dataset(group, name, memory_type, file_type, dims, array.data(), kChecksum);
    write_field_attributes(dataset.get(), info);
    grid.attributes.push_back(
        {display_name(info), "Scalar", {path, {n}, !is_double, static_cast<int>(sizeof(T))}});
  } else if constexpr (kIsEigen<T>) {
    // Vec<1> and Mat<1> are the same type: the declared rank, not the type, tells them apart.
    constexpr int R = T::RowsAtCompileTime, C = T::ColsAtCompileTime;
    static_assert(R == Dim && (C == 1 || C == Dim), "result writer: unexpected field shape");
    bool written = false;
    if constexpr (C == 1) {
      if (info.rank == FieldRank::vector) {
        write_vector<Dim>(group, group_path, info, array, grid);
        written = true;
      }
    }
    if constexpr (C == Dim) {
      if (!written && info.rank == FieldRank::tensor) {
        write_tensor<Dim>(group, group_path, info, array, grid);
        written = true;
      }
    }
    if (!written)
      throw std::logic_error("result writer: field " + name + " does not match its rank");
  } else {
    static_assert(kUnsupportedField<T>, "result writer: unsupported field type");
  }
}

/// The step's fragment table: one row per fragment (damage/fragments.hpp), columns named and
/// with units as in /diagnostics; vectors padded to x, y, z.
template <int Dim>
void write_fragments(hid_t group, const std::string& group_path, const FragmentTable<Dim>& table) {
  const std::string mass_unit(unit_in_dimension("kg", Dim));
  const std::vector<std::string> names(std::begin(fmt::kFragmentColumns),
                                       std::end(fmt::kFragmentColumns));
  const std::vector<std::string> units{"1", "1",   mass_unit, "m",   "m",
                                       "m", "m/s", "m/s",     "m/s", "m"};
  const std::size_t columns = names.size(), rows = table.fragments.size();
  std::vector<double> values(rows * columns, 0.0);
  for (std::size_t r = 0; r < rows; ++r) {
    const Fragment<Dim>& f = table.fragments[r];
    double* row = values.data() + r * columns;
    row[0] = f.body;
    row[1] = static_cast<double>(f.particle_count);
    row[2] = f.mass;
    for (int d = 0; d < Dim; ++d) {
      row[3 + d] = f.centroid[d];
      row[6 + d] = f.velocity[d];
    }
    row[9] = f.radius_of_gyration;
  }
  const std::array<hsize_t, 2> dims{rows, columns};
  hdf5::Handle dataset = hdf5::write_dataset(group, fmt::kFragmentsName, H5T_NATIVE_DOUBLE,
                                             H5T_IEEE_F64LE, dims, values.data(), kChecksum);
  write_text(dataset.get(), fmt::kColumnsAttribute, names);
  write_text(dataset.get(), fmt::kUnitsAttribute, units);
  write_text(dataset.get(), fmt::kDescriptionAttribute,
             "connected components through intact bonds, by decreasing mass; row r is "
             "fragment r of the field 'fragment' (" +
                 group_path + ")");
}

/// The step's broken bonds as pairs of particle ids (id_i < id_j), for drawing cracks.
template <int Dim>
void write_broken_bonds(hid_t group, const std::string& group_path, const Particles<Dim>& p,
                        const BondList<Dim>& bonds, std::span<const double> bond_damage) {
  std::vector<std::int64_t> ids;
  for (std::size_t i = 0; i < bonds.particle_count(); ++i)
    for (std::size_t k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k) {
      const std::size_t j = bonds.neighbours[k];
      if (bond_damage[k] < 1.0 || p.id[i] >= p.id[j]) continue;
      ids.push_back(p.id[i]);
      ids.push_back(p.id[j]);
    }
  const std::array<hsize_t, 2> dims{ids.size() / 2, 2};
  hdf5::Handle dataset = hdf5::write_dataset(group, fmt::kBrokenBondsName, H5T_NATIVE_INT64,
                                             H5T_STD_I64LE, dims, ids.data(), kChecksum);
  write_text(dataset.get(), fmt::kUnitAttribute, "1");
  write_text(dataset.get(), fmt::kDescriptionAttribute,
             "ids (field 'id') of the two particles of each broken bond (" + group_path + ")");
}

/// Whether an output step writes the particle field `name` under the selection `fields`
/// (empty: all; ResultWriter::select_fields).
inline bool field_selected(std::span<const std::string> fields, std::string_view name) {
  if (fields.empty()) return true;
  if (std::find(std::begin(kAlwaysWrittenFields), std::end(kAlwaysWrittenFields), name) !=
      std::end(kAlwaysWrittenFields))
    return true;
  return std::find(fields.begin(), fields.end(), name) != fields.end();
}

/// What the packages hand over at an output step, written into the step's group: their fields
/// (of the particle count only: none before the first rates) and, for their bonds, the field
/// `fragment`, the fragments table and the broken bonds.
template <int Dim>
class StepGroupOutputs final : public PackageOutputs<Dim> {
 public:
  StepGroupOutputs(hid_t file, hid_t group, const std::string& group_path,
                   const Particles<Dim>& particles, XdmfGrid& grid, std::vector<std::string>& names,
                   std::vector<std::string>& fe_grids_xml, std::string h5_file_name,
                   std::span<const std::string> selection)
      : file_(file),
        group_(group),
        path_(group_path),
        particles_(particles),
        grid_(grid),
        names_(names),
        fe_grids_xml_(fe_grids_xml),
        h5_file_name_(std::move(h5_file_name)),
        selection_(selection) {}

  /// The part's mesh under /fe_parts/NAME (at its first output step), its fields under
  /// STEP/fe/NAME/nodes and /elements, and its Hexahedron grid for the sidecar.
  void hex_part(const HexPartOutput& part) override {
    if constexpr (Dim == 3) {
      const std::string mesh_path = std::string(fmt::kFePartsGroup) + "/" + part.name;
      const std::size_t nodes = part.reference_positions->size();
      const std::size_t cells = part.hexahedra->size();
      if (!hdf5::link_exists(file_, fmt::kFePartsGroup))
        hdf5::checked(H5Gcreate2(file_, fmt::kFePartsGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      H5Gclose, std::string("HDF5: cannot create ") + fmt::kFePartsGroup);
      if (!hdf5::link_exists(file_, mesh_path)) {
        hdf5::Handle mesh = hdf5::checked(
            H5Gcreate2(file_, mesh_path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
            "HDF5: cannot create " + mesh_path);
        std::vector<double> X(3 * nodes);
        for (std::size_t n = 0; n < nodes; ++n)
          for (int d = 0; d < 3; ++d)
            X[3 * n + d] = (*part.reference_positions)[n][d];
        const std::array<hsize_t, 2> x_dims{nodes, 3};
        hdf5::Handle x =
            hdf5::write_dataset(mesh.get(), fmt::kReferencePositionName, H5T_NATIVE_DOUBLE,
                                H5T_IEEE_F64LE, x_dims, X.data(), kChecksum);
        write_text(x.get(), fmt::kUnitAttribute, "m");
        write_text(x.get(), fmt::kDescriptionAttribute, "node reference positions X");
        std::vector<std::int64_t> connectivity(8 * cells);
        for (std::size_t k = 0; k < cells; ++k)
          for (int I = 0; I < 8; ++I)
            connectivity[8 * k + I] = (*part.hexahedra)[k][I];
        const std::array<hsize_t, 2> c_dims{cells, 8};
        hdf5::Handle c = hdf5::write_dataset(mesh.get(), fmt::kHexahedraName, H5T_NATIVE_INT64,
                                             H5T_STD_I64LE, c_dims, connectivity.data(), kChecksum);
        write_text(c.get(), fmt::kUnitAttribute, "1");
        write_text(c.get(), fmt::kDescriptionAttribute,
                   "the eight node indices of each hexahedron (nodes 0-3 on one face counter-"
                   "clockwise, 4-7 above them: VTK's and XDMF's Hexahedron order)");
      }
      const std::string fe_path = path_ + "/" + fmt::kStepFeGroup;
      if (!hdf5::link_exists(group_, fmt::kStepFeGroup))
        hdf5::checked(H5Gcreate2(group_, fmt::kStepFeGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      H5Gclose, "HDF5: cannot create " + fe_path);
      const std::string part_path = fe_path + "/" + part.name;
      hdf5::Handle part_group =
          hdf5::checked(H5Gcreate2(file_, part_path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                        H5Gclose, "HDF5: cannot create " + part_path);
      hdf5::write_attribute(part_group.get(), "node_count", static_cast<std::int64_t>(nodes));
      hdf5::write_attribute(part_group.get(), "element_count", static_cast<std::int64_t>(cells));
      XdmfGrid grid;
      grid.name = part.name;
      grid.time = grid_.time;
      grid.points = nodes;
      grid.connectivity = {mesh_path + "/" + fmt::kHexahedraName, {cells, 8}, true, 8};
      const auto write_fields = [&](const char* name, const std::vector<MeshPartField>& fields,
                                    std::size_t count, std::string_view center) {
        const std::string path = part_path + "/" + name;
        hdf5::Handle g =
            hdf5::checked(H5Gcreate2(file_, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                          H5Gclose, "HDF5: cannot create " + path);
        std::vector<std::string> names;
        const std::size_t first = grid.attributes.size();
        for (const MeshPartField& field : fields) {
          if (field.scalars && field.scalars->size() == count)
            write_field<3>(g.get(), path, field.info, *field.scalars, grid);
          else if (field.vectors && field.vectors->size() == count)
            write_field<3>(g.get(), path, field.info, *field.vectors, grid);
          else if (field.tensors && field.tensors->size() == count)
            write_field<3>(g.get(), path, field.info, *field.tensors, grid);
          else
            continue;
          names.emplace_back(field.info.name);
        }
        write_text(g.get(), fmt::kFieldsAttribute, names);
        for (std::size_t a = first; a < grid.attributes.size(); ++a)
          grid.attributes[a].center = center;
      };
      write_fields(fmt::kFeNodesGroup, part.node_fields, nodes, "Node");
      write_fields(fmt::kFeElementsGroup, part.element_fields, cells, "Cell");
      fe_grids_xml_.push_back(xdmf_hexahedron_grid_xml(grid, cells, h5_file_name_));
    }
  }

  void field(const FieldInfo& info, const std::vector<double>& values) override {
    put(info, values);
  }
  void field(const FieldInfo& info, const std::vector<std::int32_t>& values) override {
    put(info, values);
  }
  void field(const FieldInfo& info, const std::vector<Vec<Dim>>& values) override {
    put(info, values);
  }
  void bonds(const BondList<Dim>& bonds, std::span<const double> bond_damage) override {
    if (bonds.particle_count() != particles_.size()) return;
    const FragmentTable<Dim> table =
        find_fragments(particles_, bonds, bond_damage, Kernel<Dim>::support());
    put(fields::fragment, table.fragment_of);
    write_fragments(group_, path_, table);
    write_broken_bonds(group_, path_, particles_, bonds, bond_damage);
  }
  void interface_force(const std::string& /*name*/, const Vec<Dim>& /*force*/) override {}

 private:
  template <class T>
  void put(const FieldInfo& info, const std::vector<T>& values) {
    if (values.size() != particles_.size() || !field_selected(selection_, info.name)) return;
    write_field<Dim>(group_, path_, info, values, grid_);
    names_.emplace_back(info.name);
  }

  hid_t file_;
  hid_t group_;
  const std::string& path_;
  const Particles<Dim>& particles_;
  XdmfGrid& grid_;
  std::vector<std::string>& names_;
  std::vector<std::string>& fe_grids_xml_;
  std::string h5_file_name_;
  std::span<const std::string> selection_;
};

/// The names of the per-particle fields the packages hand over at an output step, in order.
template <int Dim>
class FieldNameOutputs final : public PackageOutputs<Dim> {
 public:
  explicit FieldNameOutputs(std::size_t particles) : particles_(particles) {}
  void field(const FieldInfo& info, const std::vector<double>& values) override {
    add(info, values.size());
  }
  void field(const FieldInfo& info, const std::vector<std::int32_t>& values) override {
    add(info, values.size());
  }
  void field(const FieldInfo& info, const std::vector<Vec<Dim>>& values) override {
    add(info, values.size());
  }
  void bonds(const BondList<Dim>& bonds, std::span<const double>) override {
    if (bonds.particle_count() == particles_) names.emplace_back(fields::fragment.name);
  }
  void interface_force(const std::string&, const Vec<Dim>&) override {}

  std::vector<std::string> names;

 private:
  void add(const FieldInfo& info, std::size_t size) {
    if (size == particles_) names.emplace_back(info.name);
  }
  std::size_t particles_;
};

/// The packages' interface forces at an output step, in their order: names and forces.
template <int Dim>
class InterfaceForceOutputs final : public PackageOutputs<Dim> {
 public:
  void field(const FieldInfo&, const std::vector<double>&) override {}
  void field(const FieldInfo&, const std::vector<std::int32_t>&) override {}
  void field(const FieldInfo&, const std::vector<Vec<Dim>>&) override {}
  void bonds(const BondList<Dim>&, std::span<const double>) override {}
  void interface_force(const std::string& name, const Vec<Dim>& force) override {
    names.push_back(name);
    forces.push_back(force);
  }

  std::vector<std::string> names;
  std::vector<Vec<Dim>> forces;
};

}  // namespace shard::result_writing
