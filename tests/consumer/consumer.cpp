// Writes a pool through an aquapoold and reads the write back through its replica:
// the client library as a lab's renderer would use it, from an installed aquapool.
//
//   aquapool-consumer HOST:PORT      prints "read back 1 2 3 4 at version V"

#include <chrono>
#include <iostream>
#include <string>
#include <thread>

#include "client/client.hpp"
#include "client/server_address.hpp"
#include "pools/elements.hpp"

int main(int argc, char** argv) {
  namespace ap = aquapool;
  if (argc != 2) {
    std::cerr << "usage: aquapool-consumer HOST:PORT\n";
    return 2;
  }
  try {
    auto options = ap::client::options_for_server(argv[1], "");
    options.client_name = "consumer";
    options.role = "writer";
    ap::client::Client client(options);
    const auto pool = client.allocate("consumer.values", ap::protocol::PoolKind::Data, 1, 16);
    client.subscribe(pool);
    const float values[] = {1, 2, 3, 4};
    const auto ack = client.write_element(pool, 0, ap::pools::encode_floats(values));
    auto reader = client.reader(pool);
    // The update travels to the replica on its own; wait for it, 2 s at most.
    for (int tries = 0; tries < 200 && reader.acquire().version() < ack.version; ++tries) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const auto& state = reader.acquire();
    const auto read = ap::pools::decode_floats(state.element(0));
    std::cout << "read back";
    for (const float v : read) std::cout << ' ' << v;
    std::cout << " at version " << state.version() << " (acknowledged " << ack.version << ")\n";
    return state.version() == ack.version ? 0 : 1;
  } catch (const std::exception& error) {
    std::cerr << "aquapool-consumer: " << error.what() << '\n';
    return 1;
  }
}
