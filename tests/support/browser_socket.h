// A browser's WebSocket to the bridge web page's server (services/bridge_web), for the tests
// that talk to it from C++: the next message of a kind within a time limit (the socket closes
// at the limit), so that a lost message fails the test instead of hanging it.
#pragma once

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace sas::test {

class BrowserSocket {
 public:
  /// Connects to ws://127.0.0.1:PORT/ws.
  explicit BrowserSocket(std::uint16_t port) {
    boost::beast::get_lowest_layer(ws_).connect(
        boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
    ws_.handshake("127.0.0.1", "/ws");
  }
  void send(const std::string& text) { ws_.write(boost::asio::buffer(text)); }

  /// The next message whose "kind" is `kind` within `limit`, or none (the socket is then
  /// closed).
  std::optional<google::protobuf::Struct> next(const std::string& kind,
                                               std::chrono::milliseconds limit) {
    namespace beast = boost::beast;
    beast::get_lowest_layer(ws_).expires_after(limit);
    for (;;) {
      beast::flat_buffer buffer;
      beast::error_code error;
      ws_.async_read(buffer, [&](beast::error_code e, std::size_t) { error = e; });
      io_.restart();
      io_.run();
      if (error) return std::nullopt;
      google::protobuf::Struct message;
      EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(
                      beast::buffers_to_string(buffer.data()), &message)
                      .ok());
      const auto found = message.fields().find("kind");
      if (found != message.fields().end() && found->second.string_value() == kind) {
        beast::get_lowest_layer(ws_).expires_never();
        return message;
      }
    }
  }

  /// As next(), a test failure when none comes (and an empty message).
  google::protobuf::Struct expect(const std::string& kind,
                                  std::chrono::milliseconds limit = std::chrono::seconds(10)) {
    std::optional<google::protobuf::Struct> message = next(kind, limit);
    if (!message) ADD_FAILURE() << "no " << kind << " message within " << limit.count() << " ms";
    return message.value_or(google::protobuf::Struct{});
  }

 private:
  boost::asio::io_context io_;
  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_{io_};
};

}  // namespace sas::test
