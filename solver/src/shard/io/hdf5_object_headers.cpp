#include "shard/io/hdf5_object_headers.hpp"

#include <array>
#include <cstring>
#include <fstream>

namespace shard::hdf5 {

std::string object_headers_problem(hid_t file, const std::filesystem::path& path,
                                   std::string_view object) {
  std::ifstream bytes(path, std::ios::binary);
  if (!bytes) return "cannot read " + path.string() + " to check its object headers";
  std::string link;
  std::size_t start = object.starts_with('/') ? 1 : 0;
  while (start < object.size()) {
    std::size_t end = object.find('/', start);
    if (end == std::string_view::npos) end = object.size();
    link += '/';
    link += object.substr(start, end - start);
    start = end + 1;
    // The parent's header was checked in the turn before (the root's by the superblock check),
    // so these two look only at links HDF5 has verified.
    // A link HDF5 cannot look up (a parent whose checksum fails) ends the check too: the
    // caller's own look-up then reports HDF5's reason.
    const htri_t exists = H5Lexists(file, link.c_str(), H5P_DEFAULT);
    if (exists <= 0) return {};
    H5L_info_t info{};
    if (H5Lget_info(file, link.c_str(), &info, H5P_DEFAULT) < 0) return {};
    if (info.type != H5L_TYPE_HARD)
      return "the link " + link + " is not a hard link, which this format does not write (damaged)";
    std::array<char, 4> signature{};
    bytes.seekg(static_cast<std::streamoff>(info.u.address));
    if (!bytes.read(signature.data(), signature.size()))
      return "the object header of " + link + " lies past the end of the file (damaged)";
    if (std::memcmp(signature.data(), "OHDR", signature.size()) != 0)
      return "the object header of " + link +
             " is not a version 2 header (its signature is damaged)";
  }
  return {};
}

}  // namespace shard::hdf5
