// The HTTP request parser of slasim serve (slasim/serve/http_request.hpp) and the reply's bytes.
#include <string>

#include <gtest/gtest.h>

#include "slasim/serve/http_request.hpp"
#include "slasim/serve/http_server.hpp"

namespace slasim::serve {
namespace {

using State = RequestParser::State;

const std::string kPost = "POST /api/save HTTP/1.1\r\nHost: 127.0.0.1:8765\r\nContent-Length: 2\r\n\r\n{}";

TEST(HttpRequestParser, ReadsAGetWithItsHeadersAndQuery) {
  RequestParser p;
  ASSERT_EQ(p.feed("GET /api/analyze?plots=1&x=a%20b+c HTTP/1.1\r\nHost: localhost:1\r\nX-Thing:  two words \r\n\r\n"), State::Complete);
  const HttpRequest r = p.take();
  EXPECT_EQ(r.method, "GET");
  EXPECT_EQ(r.path, "/api/analyze");
  EXPECT_EQ(r.queryParameter("plots"), "1");
  EXPECT_EQ(r.queryParameter("x"), "a b c");
  EXPECT_FALSE(r.queryParameter("y").has_value());
  EXPECT_EQ(r.header("x-thing"), "two words");
  EXPECT_EQ(r.header("host"), "localhost:1");
  EXPECT_TRUE(r.keepAlive());
  EXPECT_TRUE(r.body.empty());
  EXPECT_TRUE(p.idle());
}

TEST(HttpRequestParser, ReadsABodyOfItsContentLengthWhateverTheSplit) {
  for (std::size_t piece : {std::size_t{1}, std::size_t{3}, std::size_t{17}, kPost.size()}) {
    RequestParser p;
    State s = State::Incomplete;
    for (std::size_t i = 0; i < kPost.size(); i += piece) s = p.feed(std::string_view(kPost).substr(i, piece));
    ASSERT_EQ(s, State::Complete) << piece;
    const HttpRequest r = p.take();
    EXPECT_EQ(r.method, "POST");
    EXPECT_EQ(r.body, "{}");
  }
}

TEST(HttpRequestParser, PipelinedRequestsComeOutOneAfterTheOther) {
  RequestParser p;
  const std::string get = "GET /a HTTP/1.1\r\nHost: h\r\n\r\n";
  ASSERT_EQ(p.feed(get + kPost + get), State::Complete);
  EXPECT_EQ(p.take().path, "/a");
  ASSERT_EQ(p.state(), State::Complete);
  const HttpRequest post = p.take();
  EXPECT_EQ(post.path, "/api/save");
  EXPECT_EQ(post.body, "{}");
  ASSERT_EQ(p.state(), State::Complete);
  EXPECT_EQ(p.take().path, "/a");
  EXPECT_TRUE(p.idle());
}

// The attack of issue 19: a refused request's body is itself a request. The parser reads the
// declared body as a body, never as the next request.
TEST(HttpRequestParser, ABodyThatLooksLikeARequestIsABody) {
  RequestParser p;
  const std::string outer = "POST /api/analyze HTTP/1.1\r\nHost: 127.0.0.1:8765\r\nOrigin: http://attacker.example\r\n"
                            "Content-Length: " + std::to_string(kPost.size()) + "\r\n\r\n" + kPost;
  ASSERT_EQ(p.feed(outer), State::Complete);
  const HttpRequest r = p.take();
  EXPECT_EQ(r.path, "/api/analyze");
  EXPECT_EQ(r.body, kPost);
  EXPECT_TRUE(p.idle());
}

TEST(HttpRequestParser, BareLineFeedsAndLeadingBlankLinesAreAccepted) {
  RequestParser p;
  ASSERT_EQ(p.feed("\r\n\nGET / HTTP/1.0\nUser-Agent: x\n\n"), State::Complete);
  const HttpRequest r = p.take();
  EXPECT_EQ(r.path, "/");
  EXPECT_EQ(r.minor_version, 0);
  EXPECT_FALSE(r.keepAlive());  // HTTP/1.0 connections are closed after the reply
}

TEST(HttpRequestParser, ConnectionCloseIsHonoured) {
  RequestParser p;
  ASSERT_EQ(p.feed("GET / HTTP/1.1\r\nHost: h\r\nConnection: Close\r\n\r\n"), State::Complete);
  EXPECT_FALSE(p.take().keepAlive());
}

TEST(HttpRequestParser, HttpOneZeroHasNoContinue) {
  RequestParser p;
  ASSERT_EQ(p.feed("POST /x HTTP/1.0\r\nExpect: 100-continue\r\nContent-Length: 3\r\n\r\n"), State::Incomplete);
  EXPECT_FALSE(p.wantsContinue());
}

// A head sent a byte at a time is parsed as it would be whole (the search resumes where it stopped).
TEST(HttpRequestParser, AHeadFedByteByByteEndsWhereItEnds) {
  const std::string head = "GET /x HTTP/1.1\r\nHost: h\r\nA: b\n\r\n";  // one bare LF, then the CRLF empty line
  RequestParser p;
  for (std::size_t i = 0; i + 1 < head.size(); ++i) ASSERT_EQ(p.feed(head.substr(i, 1)), State::Incomplete) << i;
  ASSERT_EQ(p.feed(head.substr(head.size() - 1)), State::Complete);
  const HttpRequest r = p.take();
  EXPECT_EQ(r.header("a"), "b");
  EXPECT_TRUE(p.idle());
}

TEST(HttpReply, AReplyToHeadHasTheLengthButNotTheBody) {
  HttpReply r;
  r.body = "0123456789";
  const std::string bytes = serializeReply(r, false, {}, true);
  EXPECT_NE(bytes.find("\r\nContent-Length: 10\r\n"), std::string::npos);
  EXPECT_EQ(bytes.substr(bytes.size() - 4), "\r\n\r\n");
}

TEST(HttpRequestParser, ExpectContinueIsAskedForOnceBeforeTheBody) {
  RequestParser p;
  ASSERT_EQ(p.feed("POST /x HTTP/1.1\r\nHost: h\r\nExpect: 100-continue\r\nContent-Length: 3\r\n\r\n"), State::Incomplete);
  EXPECT_TRUE(p.wantsContinue());
  p.continueSent();
  EXPECT_FALSE(p.wantsContinue());
  ASSERT_EQ(p.feed("abc"), State::Complete);
  EXPECT_EQ(p.take().body, "abc");
}

struct Refusal {
  std::string bytes;
  int status;
  std::string says;
};

class HttpRequestRefusal : public testing::TestWithParam<Refusal> {};

TEST_P(HttpRequestRefusal, IsRefusedWithItsStatusBeforeTheBodyIsRead) {
  RequestParser p;
  ASSERT_EQ(p.feed(GetParam().bytes), State::Failed);
  EXPECT_EQ(p.error().status, GetParam().status);
  EXPECT_NE(p.error().message.find(GetParam().says), std::string::npos) << p.error().message;
  EXPECT_EQ(p.error().message.find('\n'), std::string::npos);
  // Nothing after a refusal is parsed: a valid request behind it stays unread.
  EXPECT_EQ(p.feed("GET / HTTP/1.1\r\nHost: h\r\n\r\n"), State::Failed);
}

const std::string kHead = "POST /api/plots HTTP/1.1\r\nHost: h\r\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, HttpRequestRefusal,
    testing::Values(
        Refusal{kHead + "Transfer-Encoding: chunked\r\n\r\n5\r\nhello\r\n0\r\n\r\n", 411, "Content-Length"},
        Refusal{kHead + "\r\n{\"design\": {}}", 411, "needs a Content-Length"},
        Refusal{kHead + "Content-Encoding: gzip\r\nContent-Length: 20\r\n\r\n", 415, "compressed"},
        Refusal{kHead + "Content-Length: 300000000\r\n\r\n", 413, "larger than 1 MB"},
        Refusal{kHead + "Content-Length: -5\r\n\r\n", 400, "whole number"},
        Refusal{kHead + "Content-Length: 99999999999999999999999\r\n\r\n", 400, "whole number"},
        Refusal{kHead + "Content-Length: 2\r\nContent-Length: 3\r\n\r\n", 400, "twice"},
        Refusal{kHead + "Content-Length: +5\r\n\r\nhello", 400, "whole number"},
        Refusal{kHead + "Content-Length: 5\r\nTransfer-Encoding: chunked\r\n\r\nhello", 411, "Content-Length"},
        Refusal{"GET / HTTP/1.1\r\nHost : h\r\n\r\n", 400, "malformed header line"},
        Refusal{"GET / HTTP/1.1\r\nHost: a\r\nHost: b\r\n\r\n", 400, "Host given twice"},
        Refusal{"GET / HTTP/1.1\r\n\r\n", 400, "without a Host"},
        Refusal{"GET / HTTP/2.0\r\nHost: h\r\n\r\n", 505, "HTTP/1.0 and HTTP/1.1"},
        Refusal{"GET http://evil.example/ HTTP/1.1\r\nHost: h\r\n\r\n", 400, "path starting with '/'"},
        Refusal{"GARBAGE\r\n\r\n", 400, "malformed request line"},
        Refusal{"GET  / HTTP/1.1\r\nHost: h\r\n\r\n", 400, "malformed request line"},
        Refusal{"GET / HTTP/1.1\r\nHost: h\r\n folded\r\n\r\n", 400, "folded"},
        Refusal{"GET / HTTP/1.1\r\nHost h\r\n\r\n", 400, "malformed header line"},
        Refusal{"GET / HTTP/1.1\r\nHost: h\x01\r\n\r\n", 400, "control character"},
        Refusal{"GET /" + std::string(9000, 'a') + " HTTP/1.1\r\n\r\n", 414, "request line longer"},
        Refusal{"GET / HTTP/1.1\r\n" + std::string(20000, 'x'), 431, "request head larger"},
        Refusal{[] {
                  std::string s = "GET / HTTP/1.1\r\nHost: h\r\n";
                  for (int i = 0; i < 101; ++i) s += "X-A: b\r\n";
                  return s + "\r\n";
                }(),
                431, "more than 100 header fields"}));

TEST(HttpRequestParser, TheHeadLimitHoldsWhileTheBytesArrive) {
  // A head that never ends is refused once it passes the limit, not buffered for ever.
  RequestParser p;
  State s = p.feed("GET / HTTP/1.1\r\nHost: h\r\n");
  for (int i = 0; i < 2000 && s == State::Incomplete; ++i) s = p.feed("X-Slow: 1\r\n");
  EXPECT_EQ(s, State::Failed);
  EXPECT_EQ(p.error().status, 431);
}

TEST(HttpReply, SerializesStatusLengthConnectionAndHeadersWithoutLineBreaks) {
  HttpReply r;
  r.status = 403;
  r.body = "{}";
  r.headers = {{"Content-Disposition", "attachment; filename=\"a\r\nSet-Cookie: x\""}};
  const std::string bytes = serializeReply(r, true, {{"Cache-Control", "no-store"}});
  EXPECT_EQ(bytes.rfind("HTTP/1.1 403 Forbidden\r\n", 0), 0u);
  EXPECT_NE(bytes.find("\r\nContent-Length: 2\r\n"), std::string::npos);
  EXPECT_NE(bytes.find("\r\nConnection: close\r\n"), std::string::npos);
  EXPECT_EQ(bytes.find("Keep-Alive"), std::string::npos);
  EXPECT_NE(bytes.find("\r\nCache-Control: no-store\r\n"), std::string::npos);
  EXPECT_EQ(bytes.find("\r\nSet-Cookie"), std::string::npos);  // a header value cannot start a header
  EXPECT_EQ(bytes.substr(bytes.size() - 6), "\r\n\r\n{}");
}

}  // namespace
}  // namespace slasim::serve
