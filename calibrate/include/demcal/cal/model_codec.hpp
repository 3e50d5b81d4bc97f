// Byte encodings of the model seam's types (macro_model.hpp) for the ensemble executor: what
// a rank is sent to run one triaxial test or one fake-model evaluation, and what it sends
// back. Every double is copied bit for bit, so a result is the same wherever it was computed.
#pragma once

#include "demcal/cal/macro_model.hpp"
#include "demcal/ens/bytes.hpp"

namespace demcal::cal {

void put(ens::ByteWriter& w, const TestRequest& r);
void get(ens::ByteReader& r, TestRequest& out);
void put(ens::ByteWriter& w, const ModelInput& in);
void get(ens::ByteReader& r, ModelInput& out);
void put(ens::ByteWriter& w, const TestOutcome& t);
void get(ens::ByteReader& r, TestOutcome& out);
void put(ens::ByteWriter& w, const MacroResult& m);
void get(ens::ByteReader& r, MacroResult& out);

// The whole value as bytes, and back (throws std::runtime_error on bytes of another type).
template <class T>
ens::Bytes encode(const T& value) {
  ens::ByteWriter w;
  put(w, value);
  return w.take();
}
template <class T>
T decode(const ens::Bytes& bytes) {
  ens::ByteReader r(bytes);
  T value;
  get(r, value);
  if (!r.done()) throw std::runtime_error("model_codec: trailing bytes");
  return value;
}

}  // namespace demcal::cal
