// The CommandList opcodes have one table (src/render/command_ops.h): the script runtime defines
// __decoOp from it at boot, and the prelude files read their opcodes from __decoOp, spelling no
// opcode number themselves.
#include <fstream>
#include <regex>
#include <sstream>

#include "render/command_ops.h"
#include "script_test_support.h"

namespace deco::test {
namespace {

class CommandOps : public ScriptTest {};

TEST_F(CommandOps, TheRuntimeDefinesTheCppTable) {
  for (const OpInfo& op : kCommandOps)
    EXPECT_EQ(number("__decoOp." + std::string(op.name)), op.value) << op.name;
  EXPECT_EQ(number("Object.keys(__decoOp).length"), std::size(kCommandOps));
  EXPECT_EQ(kCommandOps[0].name, "Line");
  EXPECT_EQ(static_cast<int>(Op::Image), 21);
}

TEST_F(CommandOps, ThePreludeSpellsNoOpcodeNumber) {
  for (const char* name : {"render_api.js", "geometry.js", "generalized_cylinder.js"}) {
    std::ifstream in(std::string(DECO_SOURCE_DIR) + "/src/script/js/" + name);
    ASSERT_TRUE(in) << name;
    std::stringstream text;
    text << in.rdbuf();
    std::smatch match;
    std::string source = text.str();
    EXPECT_FALSE(std::regex_search(source, match, std::regex(R"(OP_[A-Z_]+ = [0-9])")))
        << name << " defines " << match.str() << " instead of reading __decoOp";
    EXPECT_NE(source.find("__decoOp"), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace deco::test
