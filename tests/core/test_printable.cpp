// printable_text and the Status messages built with it: control characters and bytes that are not
// UTF-8 are escaped, valid UTF-8 is kept, and escaping twice changes nothing.
#include <string>

#include "pathrail/core/printable.hpp"
#include "pathrail/core/status.hpp"
#include "test_helpers.hpp"

using pathrail::ErrorCode;
using pathrail::is_printable_text;
using pathrail::printable_text;
using pathrail::Status;

TEST_SUITE("Printable") {
  TEST_CASE("printable_text escapes C0 controls, DEL and C1 controls, keeps other UTF-8") {
    CHECK(printable_text("plain name") == "plain name");
    CHECK(printable_text("a\nb\rc\td") == "a\\nb\\rc\\td");
    CHECK(printable_text("\x1b[31mred") == "\\x1b[31mred");
    CHECK(printable_text(std::string("a\0b", 3)) == "a\\x00b");
    CHECK(printable_text("\x7f") == "\\x7f");
    CHECK(printable_text("\xc2\x9b" "31m") == "\\u009b31m");  // C1 CSI, as UTF-8
    CHECK(printable_text("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x8e\xa5") == "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x8e\xa5");
    CHECK(printable_text("back\\slash") == "back\\slash");
  }

  TEST_CASE("printable_text escapes each byte that is not valid UTF-8") {
    CHECK(printable_text("\x9b") == "\\x9b");                  // a lone C1 byte (CSI on 8-bit terminals)
    CHECK(printable_text("\xc3") == "\\xc3");                  // truncated sequence
    CHECK(printable_text("\xc0\xaf") == "\\xc0\\xaf");         // overlong '/'
    CHECK(printable_text("\xed\xa0\x80") == "\\xed\\xa0\\x80");  // a surrogate
    CHECK(printable_text("\xf4\x90\x80\x80") == "\\xf4\\x90\\x80\\x80");  // past U+10FFFF
    CHECK(printable_text("ok\xffok") == "ok\\xffok");
  }

  TEST_CASE("printable_text is idempotent and is_printable_text agrees with it") {
    for (const std::string& s : {std::string("a\x1b" "b\n"), std::string("\xff\xc2\x85"), std::string("fine")}) {
      const std::string once = printable_text(s);
      CHECK(printable_text(once) == once);
      CHECK(is_printable_text(once));
      CHECK(is_printable_text(s) == (once == s));
    }
  }

  TEST_CASE("a Status is one printable line whatever its location and message hold") {
    const Status s(ErrorCode::kUnresolvedName, "/rails/0/path\n", "no path named \"x\x1b[2J\ny\"");
    CHECK(s.location() == "/rails/0/path\\n");
    CHECK(s.message() == "no path named \"x\\x1b[2J\\ny\"");
    CHECK(s.to_string().find('\n') == std::string::npos);
    CHECK(s.with_location_prefix("/a").location() == "/a/rails/0/path\\n");
  }
}
