// Writes one encoded sample of every message type into a directory: the decoder
// fuzzer's seed corpus. Run once after a wire format change:
//   decoder_corpus_gen tests/fuzz/corpus/decoder

#include <cstdio>
#include <fstream>
#include <string>

#include "protocol/codec.hpp"
#include "sample_messages.hpp"

int main(int argc, char** argv) {
  namespace protocol = aquapool::protocol;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
    return 2;
  }
  for (const auto& envelope : protocol::samples::all_messages()) {
    const auto name = protocol::message_type_name(protocol::type_of(envelope.message));
    const protocol::Bytes bytes = protocol::encode(envelope);
    std::ofstream out(std::string(argv[1]) + "/" + std::string(name) + ".bin", std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      std::fprintf(stderr, "cannot write %s in %s\n", std::string(name).c_str(), argv[1]);
      return 1;
    }
  }
  return 0;
}
