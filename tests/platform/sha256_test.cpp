// SHA-256 against the FIPS 180-2 example digests (appendix B) and NIST's
// "one million a" vector.
#include "platform/sha256.h"

#include <gtest/gtest.h>

#include <string>

namespace stereovp {
namespace {

std::string sha(const std::string& text) {
    Sha256 h;
    h.update(text);
    return h.hex_digest();
}

TEST(Sha256, FipsExamples) {
    EXPECT_EQ(sha(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, MillionAsInUnevenPieces) {
    Sha256 h;
    const std::string chunk(997, 'a');  // crosses block boundaries at every offset
    std::size_t done = 0;
    while (done + chunk.size() <= 1000000) {
        h.update(chunk);
        done += chunk.size();
    }
    h.update(std::string(1000000 - done, 'a'));
    EXPECT_EQ(h.hex_digest(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

}  // namespace
}  // namespace stereovp
