#include "core/errors.h"

namespace sdomain {

namespace {
std::string with_column(const char* what, int column) {
    std::string m = what;
    if (column > 0) m += " (column " + std::to_string(column) + ")";
    return m;
}
} // namespace

std::string describe(const input_error& e) { return with_column(e.what(), e.column()); }
std::string describe(const unsupported_error& e) { return with_column(e.what(), e.column()); }

} // namespace sdomain
