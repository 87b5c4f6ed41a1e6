// The inputs of past fuzzer findings (fuzz/, scripts/fuzz), kept minimized in
// fuzz/corpus/TARGET/regression-*: each must now be refused cleanly, as the target checks it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "studio/client_message.h"

namespace deco {
namespace {

namespace fs = std::filesystem;

// The contents of fuzz/corpus/TARGET/regression-*.
std::vector<std::pair<std::string, std::string>> regressions(const std::string& target) {
  std::vector<std::pair<std::string, std::string>> inputs;
  for (const auto& entry : fs::directory_iterator(fs::path(DECO_SOURCE_DIR) / "fuzz" / "corpus" / target)) {
    if (entry.path().filename().string().rfind("regression-", 0) != 0) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    inputs.emplace_back(entry.path().filename().string(), bytes.str());
  }
  return inputs;
}

// client_message: a parse error quoted the bytes it read, invalid UTF-8 among them, and the
// `error` reply holding that message could not be serialised (nlohmann's type_error 316 escaped
// the session). The message now shows such bytes as \xNN.
TEST(FuzzFindings, ClientMessagesGetAnErrorReplyThatSerialises) {
  auto inputs = regressions("client_message");
  ASSERT_FALSE(inputs.empty());
  for (const auto& [name, text] : inputs) {
    try {
      parseClientMessage(text);
      ADD_FAILURE() << name << ": accepted";
    } catch (const MessageError& e) {
      std::string reply;
      EXPECT_NO_THROW(reply = errorReply(e).dump()) << name;
      EXPECT_NE(reply.find("not valid JSON"), std::string::npos) << name << ": " << reply;
    }
  }
  try {
    parseClientMessage("[\"\xff\"]");
    ADD_FAILURE() << "accepted";
  } catch (const MessageError& e) {
    EXPECT_NE(e.message.find("last read: '\"\\xff'"), std::string::npos) << e.message;
  }
}

}  // namespace
}  // namespace deco
