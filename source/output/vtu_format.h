#ifndef dcmpm_output_vtu_format_h
#define dcmpm_output_vtu_format_h

// The pieces of VTK's XML format that the particle and grid writers share
// (private to source/output/).

#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>

namespace dcmpm
{
  namespace VtuFormat
  {
    /// The XML declaration and the opening VTKFile element of @p type
    /// ("UnstructuredGrid" or "PUnstructuredGrid"), 64-bit headers.
    inline void
    write_header(std::ostream &out, const char *type)
    {
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type
          << "\" version=\"1.0\" byte_order=\"LittleEndian\" "
             "header_type=\"UInt64\">\n";
    }

    /// VTK's inline binary: base64 of a UInt64 byte count followed by the
    /// data, padded with '=' to a multiple of four characters.
    template <typename T>
    void
    write_base64(std::ostream &out, const std::vector<T> &values)
    {
      using namespace boost::archive::iterators;
      using Encoder = base64_from_binary<transform_width<const char *, 6, 8>>;
      const std::uint64_t bytes = values.size() * sizeof(T);
      std::vector<char>   raw(sizeof(bytes) + bytes);
      std::memcpy(raw.data(), &bytes, sizeof(bytes));
      if (bytes > 0)
        std::memcpy(raw.data() + sizeof(bytes), values.data(), bytes);
      const std::string encoded(Encoder(raw.data()),
                                Encoder(raw.data() + raw.size()));
      out << encoded << std::string((4 - encoded.size() % 4) % 4, '=');
    }

    /// One DataArray of VTK type @p type (Float64, Int64, UInt8, ...),
    /// unnamed if @p name is empty.
    template <typename T>
    void
    write_array(std::ostream         &out,
                const char           *type,
                const std::string    &name,
                const unsigned int    n_components,
                const std::vector<T> &values)
    {
      out << "        <DataArray type=\"" << type << "\"";
      if (!name.empty())
        out << " Name=\"" << name << "\"";
      if (n_components > 1)
        out << " NumberOfComponents=\"" << n_components << "\"";
      out << " format=\"binary\">\n          ";
      write_base64(out, values);
      out << "\n        </DataArray>\n";
    }

    /// The PDataArray line of a .pvtu record.
    inline void
    write_record_array(std::ostream      &out,
                       const char        *type,
                       const std::string &name,
                       const unsigned int n_components)
    {
      out << "      <PDataArray type=\"" << type << "\"";
      if (!name.empty())
        out << " Name=\"" << name << "\"";
      if (n_components > 1)
        out << " NumberOfComponents=\"" << n_components << "\"";
      out << "/>\n";
    }
  } // namespace VtuFormat
} // namespace dcmpm

#endif
