// emit_all (emit.hpp): the four files of `gaingen design` from one tables section.
#include "emit_parts.hpp"

namespace srpctl::gaingen {

GeneratedFiles emit_all(const EmitInput& in) {
  const TablesSection tables = tables_section(in);
  return GeneratedFiles{
      emit_header(in, tables), emit_c_header(in, tables.sha256), emit_c_source(in, tables.sha256),
      [&in, sha = tables.sha256](const std::function<void(std::string_view)>& sink) { emit_json(in, sha, sink); }};
}

}  // namespace srpctl::gaingen
