#pragma once
// Builtin options of the operators the hand models use, read from an Operator table.

#include <string>

#include "pipeline/hand/flatbuffer.hpp"
#include "pipeline/hand/tflite_model.hpp"

namespace ace::hand::tflite {

// Fills op.options from the operator table; op.code must already be set. Operators whose
// options this reader does not know keep the defaults. Errors go to the reader.
void read_options(fb::Reader& reader, const fb::Table& op_table, Operator& op,
                  const std::string& where);

}  // namespace ace::hand::tflite
