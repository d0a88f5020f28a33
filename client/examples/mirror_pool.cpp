// The client library in one page: connect, allocate a data pool, subscribe to it,
// write a batch and read the replica the way a render thread would.
//
//   aquapoold --port 7400 &            (no token: loopback only)
//   aquapool_client_example --server 127.0.0.1:7400
//   aquapool_client_example --transport dds      (no server: Cyclone DDS on loopback)

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "client/client.hpp"
#include "client/transport_cli.hpp"
#include "pools/elements.hpp"

int main(int argc, char** argv) {
  namespace ap = aquapool;
  CLI::App app{"aquapool_client_example: allocate, subscribe, write and read one pool"};
  ap::client::TransportFlags transport;
  ap::client::add_transport_options(app, transport);
  CLI11_PARSE(app, argc, argv);

  try {
    auto options = ap::client::client_options(transport);
    options.client_name = "mirror-example";
    options.role = "writer";  // the default config's writer may allocate, read and write

    // 1. Connect: the constructor authenticates and syncs the clock, or throws.
    ap::client::Client client(options);

    // 2. Allocate (or, if it exists with this shape, attach to) a pool of 4 floats × 2.
    const auto pool = client.allocate("example.mirror", ap::protocol::PoolKind::Data, 2, 16);

    // 3. Subscribe: the snapshot is in the replica when this returns; the callback
    //    sees every later update on the client's event thread.
    client.subscribe(pool, [](const ap::pools::Pool& state, const ap::protocol::Update& update) {
      std::cout << "update: version " << state.version() << ", " << update.commits << " commit(s)\n";
    });

    // 4. Write one atomic batch of both elements and wait for the acknowledgement.
    const float values[] = {1, 2, 3, 4};
    const auto bytes = ap::pools::encode_floats(values);
    const auto ack = client.write(pool, {{0, 1, bytes}, {1, 1, bytes}});
    std::cout << "committed version " << ack.version << '\n';

    // 5. The render thread's view: lock-free, always one whole commit.
    auto reader = client.reader(pool);
    const auto& now = reader.acquire();
    std::cout << "replica at version " << now.version() << ", element 1 = "
              << ap::pools::decode_floats(now.element(1))[0] << "...\n";
    std::cout << "clock offset to server: " << client.clock_estimate().offset_ns << " ns\n";
  } catch (const ap::protocol::ProtocolError& error) {
    std::cerr << error.what() << '\n';
    return 1;
  }
  return 0;
}
