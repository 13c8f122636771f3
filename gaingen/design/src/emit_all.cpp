// emit_all (emit.hpp): the four files of `gaingen design` from one tables section.
#include "emit_parts.hpp"

namespace srpctl::gaingen {

GeneratedFiles emit_all(const EmitInput& in) {
  const TablesSection tables = tables_section(in);
  return GeneratedFiles{emit_header(in, tables), emit_c_header(in, tables.sha256), emit_c_source(in, tables.sha256),
                        emit_json(in, tables.sha256)};
}

}  // namespace srpctl::gaingen
