// SPDX-License-Identifier: GPL-3.0-or-later
// Live-link stream decoder: chunking independence, garbage, every single-bit corruption of a
// frame, unknown types and versions, truncation, oversize lengths, bounded queue, callbacks,
// and a 200k-buffer randomized smoke test (fixed seed) of the accounting invariants.
#include <QElapsedTimer>
#include <QtTest>

#include <stdexcept>

#include "link/link_codec.h"
#include "link/link_decoder.h"
#include "link_test_util.h"
#include "random.h"

using namespace starcal;
using namespace starcal::link;
using namespace starcal::link::testutil;

namespace {

struct Result {
  std::vector<Frame> frames;
  DecoderCounters c;
};

// Feeds bytes in chunks chosen by rng (chunk 0: all at once), then finish().
Result decode(const std::vector<std::uint8_t>& b, Rng* chunker = nullptr, std::size_t max_chunk = 64,
              DecoderOptions opts = {}) {
  FrameDecoder d(opts);
  Result r;
  d.setCallback([&](const Frame& f) { r.frames.push_back(f); });
  std::size_t at = 0;
  while (at < b.size()) {
    const std::size_t n = chunker ? std::min(b.size() - at, std::size_t(1 + below(*chunker, max_chunk))) : b.size();
    d.feed(b.data() + at, n);
    at += n;
    const std::string bad = checkInvariants(d);
    if (!bad.empty()) qFatal("invariant broken: %s", bad.c_str());
  }
  d.finish();
  r.c = d.counters();
  return r;
}

bool sameFrames(const std::vector<Frame>& a, const std::vector<Frame>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!sameFrame(a[i], b[i])) return false;
  return true;
}

std::vector<std::uint8_t> timeSyncFrame(std::uint32_t seq) {
  TimeSync t;
  t.device_ns = 1'000'000'000LL * seq;
  t.tai_ns = 1'700'000'000'000'000'000LL + t.device_ns;
  t.pps_counter = seq;
  t.accuracy_ns = 20;
  t.reference = 1;
  t.tai_minus_utc_s = 37;
  FrameHeader h;
  h.sequence = seq;
  h.tov_ns = t.device_ns;
  auto f = encodeFrame(h, t);
  for (std::size_t i = 2; i < f.size(); ++i)
    if (f[i - 1] == kSync0 && f[i] == kSync1) qFatal("test frame contains a sync word");
  return f;
}

void append(std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) { a.insert(a.end(), b.begin(), b.end()); }

}  // namespace

class TstLinkDecoder : public QObject {
  Q_OBJECT
 private slots:
  void byteByByteAndAnyChunking() {
    Rng rng(1);
    const Stream s = randomStream(rng, 300, 50);
    const Result whole = decode(s.bytes);
    QCOMPARE(whole.frames.size(), s.frames.size());
    QVERIFY(sameFrames(whole.frames, s.frames));
    QCOMPARE(whole.c.frames_ok, std::uint64_t(300));
    QCOMPARE(whole.c.bytes_skipped, std::uint64_t(0));
    QCOMPARE(whole.c.bytes_in_frames, std::uint64_t(s.bytes.size()));
    QCOMPARE(whole.c.resyncs, std::uint64_t(0));
    Rng ones(0);
    const Result bytewise = decode(s.bytes, &ones, 1);
    QVERIFY(sameFrames(bytewise.frames, s.frames));
    QVERIFY(bytewise.c == whole.c);
    for (std::size_t max_chunk : {7u, 100u, 5000u, 200000u}) {
      Rng ch(max_chunk);
      const Result r = decode(s.bytes, &ch, max_chunk);
      QVERIFY(sameFrames(r.frames, s.frames));
      QVERIFY(r.c == whole.c);
    }
  }
  void pollQueue() {
    Rng rng(2);
    const Stream s = randomStream(rng, 20);
    FrameDecoder d;
    d.feed(s.bytes);
    QCOMPARE(d.queued(), std::size_t(20));
    for (const Frame& want : s.frames) {
      const auto f = d.poll();
      QVERIFY(f.has_value());
      QVERIFY(sameFrame(*f, want));
    }
    QVERIFY(!d.poll().has_value());
  }
  void garbageBetweenFrames() {
    Rng rng(3);
    std::vector<std::uint8_t> bytes;
    std::vector<Frame> want;
    std::uint64_t garbage = 0;
    for (int i = 0; i < 200; ++i) {
      std::vector<std::uint8_t> g = randomBytes(rng, below(rng, 300));
      garbage += g.size();
      append(bytes, g);
      want.push_back(appendRandomFrame(rng, bytes));
    }
    const Result r = decode(bytes);
    QVERIFY(sameFrames(r.frames, want));
    QCOMPARE(r.c.bytes_skipped, garbage);
    QCOMPARE(r.c.frames_ok, std::uint64_t(200));
    Rng ch(4);
    const Result r2 = decode(bytes, &ch, 33);
    QVERIFY(sameFrames(r2.frames, want));
    QVERIFY(r2.c == r.c);
  }
  void everySingleBitFlipIsCountedAndResynchronised() {
    const auto a = timeSyncFrame(1), b = timeSyncFrame(2), c = timeSyncFrame(3);
    for (std::size_t bit = 0; bit < b.size() * 8; ++bit) {
      std::vector<std::uint8_t> bb = b;
      bb[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
      std::vector<std::uint8_t> bytes = a;
      append(bytes, bb);
      append(bytes, c);
      const Result r = decode(bytes);
      const QString where = QString("bit %1 (byte %2)").arg(bit).arg(bit / 8);
      QVERIFY2(r.frames.size() == 2, qPrintable(where));
      QVERIFY2(r.frames[0].header.sequence == 1 && r.frames[1].header.sequence == 3, qPrintable(where));
      QVERIFY2(r.c.bytes_skipped == b.size(), qPrintable(where));
      const std::size_t byte = bit / 8;
      if (byte < 2) {
        QVERIFY2(r.c.crcFailures() == 0, qPrintable(where));  // no sync word: plain garbage
      } else if (byte < kHeaderSize) {
        QVERIFY2(r.c.bad_header_crc == 1 && r.c.bad_payload_crc == 0, qPrintable(where));
      } else {
        QVERIFY2(r.c.bad_header_crc == 0 && r.c.bad_payload_crc == 1, qPrintable(where));
      }
      QCOMPARE(r.c.resyncs, std::uint64_t(1));
    }
  }
  void randomDoubleBitFlipsInHeaderAreCaught() {
    // CRC-16/CCITT detects every 2-bit error in a 24-byte header.
    Rng rng(6);
    const auto a = timeSyncFrame(1), b = timeSyncFrame(2);
    for (int i = 0; i < 3000; ++i) {
      std::vector<std::uint8_t> bb = b;
      const std::size_t b1 = 16 + below(rng, 24 * 8 - 16), b2 = 16 + below(rng, 24 * 8 - 16);
      if (b1 == b2) continue;
      bb[b1 / 8] ^= static_cast<std::uint8_t>(1u << (b1 % 8));
      bb[b2 / 8] ^= static_cast<std::uint8_t>(1u << (b2 % 8));
      std::vector<std::uint8_t> bytes = bb;
      append(bytes, a);
      const Result r = decode(bytes);
      QVERIFY(r.frames.size() == 1 && r.c.bad_header_crc == 1);
    }
  }
  void unknownTypeSkippedByLength() {
    const auto a = timeSyncFrame(1), c = timeSyncFrame(3);
    std::vector<std::uint8_t> bytes = a;
    FrameHeader h;
    h.type = 0x42;
    std::vector<std::uint8_t> payload(777, kSync0);  // full of EB: must not matter
    for (std::size_t i = 1; i < payload.size(); i += 2) payload[i] = kSync1;
    appendRawFrame(bytes, h, payload.data(), payload.size());
    h.type = 0xC0;  // vendor-private, empty
    appendRawFrame(bytes, h, nullptr, 0);
    append(bytes, c);
    const Result r = decode(bytes);
    QCOMPARE(r.frames.size(), std::size_t(2));
    QCOMPARE(r.c.unknown_type, std::uint64_t(2));
    QCOMPARE(r.c.bytes_skipped, std::uint64_t(0));
    QCOMPARE(r.c.bytes_in_frames, std::uint64_t(bytes.size()));
  }
  void otherMajorVersionSkipped() {
    std::vector<std::uint8_t> bytes;
    FrameHeader h;
    h.version_major = 2;
    h.type = 0x01;  // a v2 IMU frame we cannot interpret
    std::vector<std::uint8_t> payload(100, 0x55);
    appendRawFrame(bytes, h, payload.data(), payload.size());
    append(bytes, timeSyncFrame(1));
    const Result r = decode(bytes);
    QCOMPARE(r.frames.size(), std::size_t(1));
    QCOMPARE(r.c.unsupported_major, std::uint64_t(1));
    QCOMPARE(r.c.bytes_skipped, std::uint64_t(0));
  }
  void minorVersion2WithAppendedFieldsDecodesAsV1() {
    Rng rng(7);
    for (std::size_t k = 0; k < std::variant_size_v<Message>; ++k) {
      const Message m = randomMessage(rng, k, 10);
      std::vector<std::uint8_t> payload = encodePayload(m);
      for (int i = 0; i < 24; ++i) payload.push_back(static_cast<std::uint8_t>(rng.next()));  // new fields
      FrameHeader h;
      h.version_minor = 2;
      h.type = static_cast<std::uint8_t>(messageType(m));
      h.tov_ns = impliedTov(m).value_or(99);
      std::vector<std::uint8_t> bytes;
      appendRawFrame(bytes, h, payload.data(), payload.size());
      const Result r = decode(bytes);
      QVERIFY2(r.frames.size() == 1, messageTypeName(h.type));
      QVERIFY2(sameMessage(r.frames[0].message, m), messageTypeName(h.type));
      QCOMPARE(r.frames[0].header.version_minor, std::uint8_t(2));
      QCOMPARE(r.c.newer_minor, std::uint64_t(1));
    }
  }
  void truncatedFrameAtEnd() {
    const auto a = timeSyncFrame(1), b = timeSyncFrame(2);
    for (std::size_t cut = 1; cut < b.size(); ++cut) {
      std::vector<std::uint8_t> bytes = a;
      bytes.insert(bytes.end(), b.begin(), b.begin() + static_cast<std::ptrdiff_t>(cut));
      FrameDecoder d;
      d.feed(bytes);
      QCOMPARE(d.queued(), std::size_t(1));
      QCOMPARE(d.pendingBytes(), cut);
      QVERIFY(checkInvariants(d).empty());
      d.finish();
      QCOMPARE(d.counters().truncated, std::uint64_t(cut >= 2 ? 1 : 0));  // a lone EB is not a frame
      QCOMPARE(d.counters().bytes_skipped, std::uint64_t(cut));
      QCOMPARE(d.pendingBytes(), std::size_t(0));
      QVERIFY(checkInvariants(d).empty());
      d.feed(b);  // the decoder is usable after finish()
      QCOMPARE(d.queued(), std::size_t(2));
    }
  }
  void truncatedFrameFollowedByGoodFrame() {
    // A frame cut short (bytes lost on a serial line) must not swallow the next one.
    Rng rng(8);
    for (int i = 0; i < 300; ++i) {
      std::vector<std::uint8_t> bytes;
      appendRandomFrame(rng, bytes);
      bytes.resize(1 + below(rng, static_cast<std::uint32_t>(bytes.size() - 1)));
      std::vector<Frame> want;
      for (int k = 0; k < 3; ++k) want.push_back(appendRandomFrame(rng, bytes));
      const Result r = decode(bytes);
      QVERIFY2(r.frames.size() >= 3, qPrintable(QString("case %1").arg(i)));
      // The last three are the intact frames (a cut frame can never pass both CRCs... almost:
      // the check below is exact because the cut frame is missing its own CRC-32).
      std::vector<Frame> last(r.frames.end() - 3, r.frames.end());
      QVERIFY2(sameFrames(last, want), qPrintable(QString("case %1").arg(i)));
      QCOMPARE(r.frames.size(), std::size_t(3));
    }
  }
  void oversizeLengthRejected() {
    FrameHeader h;
    h.type = 0x02;
    h.payload_length = kMaxPayload + 1;
    std::uint8_t hdr[kHeaderSize];
    writeHeader(h, hdr);
    std::vector<std::uint8_t> bytes(hdr, hdr + kHeaderSize);
    append(bytes, timeSyncFrame(1));
    Result r = decode(bytes);
    QCOMPARE(r.frames.size(), std::size_t(1));
    QCOMPARE(r.c.oversize, std::uint64_t(1));
    QCOMPARE(r.c.bytes_skipped, std::uint64_t(kHeaderSize));
    // A receiver may lower the limit.
    StarList s;
    s.stars.resize(10);
    bytes = encodeFrame({}, s);
    DecoderOptions o;
    o.max_payload = 100;
    r = decode(bytes, nullptr, 64, o);
    QCOMPARE(r.frames.size(), std::size_t(0));
    QCOMPARE(r.c.oversize, std::uint64_t(1));
    QCOMPARE(r.c.bytes_skipped, std::uint64_t(bytes.size()));
  }
  void malformedPayloadCounted() {
    ImuBatch b;
    b.samples.resize(3);
    std::vector<std::uint8_t> bytes = encodeFrame({}, b);
    bytes[kHeaderSize] = 0;  // sample count 0, CRCs repaired
    fixCrcs(bytes, 0);
    append(bytes, timeSyncFrame(1));
    const Result r = decode(bytes);
    QCOMPARE(r.frames.size(), std::size_t(1));
    QCOMPARE(r.c.malformed, std::uint64_t(1));
    QCOMPARE(r.c.bytes_skipped, std::uint64_t(0));
  }
  void queueIsBounded() {
    Rng rng(9);
    const Stream s = randomStream(rng, 25);
    DecoderOptions o;
    o.max_queued_frames = 10;
    FrameDecoder d(o);
    d.feed(s.bytes);
    QCOMPARE(d.queued(), std::size_t(10));
    QCOMPARE(d.counters().queue_overflow, std::uint64_t(15));
    QCOMPARE(d.counters().frames_ok, std::uint64_t(25));
    Frame f;
    for (int i = 0; i < 10; ++i) {
      QVERIFY(d.poll(f));
      QVERIFY(sameFrame(f, s.frames[i]));  // the oldest are kept, the newest dropped
    }
    // Bounded by payload bytes as well.
    DecoderOptions ob;
    ob.max_queued_payload_bytes = 3000;
    FrameDecoder db(ob);
    StarList big;
    big.stars.resize(50);  // 1920-byte payload
    const auto fb = encodeFrame({}, big);
    db.feed(fb);
    db.feed(fb);
    QCOMPARE(db.queued(), std::size_t(1));
    QCOMPARE(db.counters().queue_overflow, std::uint64_t(1));
    QVERIFY(db.poll(f));
    db.feed(fb);
    QCOMPARE(db.queued(), std::size_t(1));
  }
  void callbackReentrancyAndExceptions() {
    const auto a = timeSyncFrame(1), b = timeSyncFrame(2);
    std::vector<std::uint8_t> bytes = a;
    append(bytes, b);
    FrameDecoder d;
    d.setCallback([&](const Frame&) { d.feed(a.data(), a.size()); });
    QVERIFY_THROWS_EXCEPTION(std::logic_error, d.feed(bytes));
    QVERIFY(checkInvariants(d).empty());
    int n = 0;
    d.setCallback([&](const Frame& f) {
      ++n;
      if (f.header.sequence == 2) throw std::runtime_error("consumer failed");
    });
    d.reset();
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, d.feed(bytes));
    QCOMPARE(n, 2);
    QVERIFY(checkInvariants(d).empty());
    d.feed(a);  // still usable
    QCOMPARE(n, 3);
    d.setCallback(nullptr);
    d.feed(a);
    QCOMPARE(d.queued(), std::size_t(1));
  }
  void hostileLengthsCostBoundedWork() {
    // Worst case for the decoder: valid headers promising maximal payloads that never come.
    // Each costs one CRC-32 over 64 KiB; 100 KiB of them must still be quick and not hang.
    std::vector<std::uint8_t> bytes;
    FrameHeader h;
    h.type = 0x02;
    h.payload_length = kMaxPayload;
    std::uint8_t hdr[kHeaderSize];
    writeHeader(h, hdr);
    while (bytes.size() < 100 * 1024) bytes.insert(bytes.end(), hdr, hdr + kHeaderSize);
    append(bytes, timeSyncFrame(1));
    QElapsedTimer t;
    t.start();
    const Result r = decode(bytes);
    const qint64 ms = t.elapsed();
    qInfo("100 KiB of hostile headers: %lld ms, %llu bad payload CRCs", static_cast<long long>(ms),
          static_cast<unsigned long long>(r.c.bad_payload_crc));
    QCOMPARE(r.frames.size(), std::size_t(1));
    QVERIFY(ms < 20000);
  }
  void randomizedSmoke200k() {
    Rng rng(20240611);
    QElapsedTimer t;
    t.start();
    std::uint64_t total_bytes = 0, frames = 0, chunk_checks = 0;
    DecoderCounters sum;
    for (int i = 0; i < 200'000; ++i) {
      std::vector<std::uint8_t> bytes;
      const std::uint32_t kind = below(rng, 8);
      Stream s;
      if (kind == 0) {
        bytes = randomBytes(rng, below(rng, 600));
      } else {
        s = randomStream(rng, below(rng, 5), 8);
        bytes = s.bytes;
        if (kind != 1) mutate(rng, bytes, s.starts);
      }
      total_bytes += bytes.size();
      const Result r = decode(bytes);
      if (kind == 1) {  // untouched: exactly the frames that were sent
        QVERIFY2(sameFrames(r.frames, s.frames), qPrintable(QString("case %1").arg(i)));
        QVERIFY(r.c.bytes_skipped == 0 && r.c.truncated == 0);
      }
      if (i % 8 == 0) {
        Rng ch(static_cast<std::uint64_t>(i));
        const Result rc = decode(bytes, &ch, 1 + below(rng, 100));
        QVERIFY2(rc.c == r.c && sameFrames(rc.frames, r.frames), qPrintable(QString("chunking, case %1").arg(i)));
        ++chunk_checks;
      }
      // A decoded frame must re-encode and decode to itself.
      for (const Frame& f : r.frames) {
        FrameHeader h = f.header;
        h.version_minor = 0;
        const Result again = decode(encodeFrame(h, f.message));
        QVERIFY(again.frames.size() == 1 && sameMessage(again.frames[0].message, f.message));
      }
      frames += r.frames.size();
      sum.bad_header_crc += r.c.bad_header_crc;
      sum.bad_payload_crc += r.c.bad_payload_crc;
      sum.malformed += r.c.malformed;
      sum.unknown_type += r.c.unknown_type;
      sum.unsupported_major += r.c.unsupported_major;
      sum.oversize += r.c.oversize;
      sum.truncated += r.c.truncated;
    }
    qInfo(
        "200k buffers, %.1f MB, %llu frames, %llu chunking checks in %lld ms; header CRC %llu, payload "
        "CRC %llu, malformed %llu, unknown %llu, major %llu, oversize %llu, truncated %llu",
        total_bytes / 1e6, static_cast<unsigned long long>(frames), static_cast<unsigned long long>(chunk_checks),
        static_cast<long long>(t.elapsed()), static_cast<unsigned long long>(sum.bad_header_crc),
        static_cast<unsigned long long>(sum.bad_payload_crc), static_cast<unsigned long long>(sum.malformed),
        static_cast<unsigned long long>(sum.unknown_type), static_cast<unsigned long long>(sum.unsupported_major),
        static_cast<unsigned long long>(sum.oversize), static_cast<unsigned long long>(sum.truncated));
    // The mutations must actually reach every rejection path.
    QVERIFY(sum.bad_header_crc > 0 && sum.bad_payload_crc > 0 && sum.malformed > 0 && sum.unknown_type > 0 &&
            sum.unsupported_major > 0 && sum.oversize > 0 && sum.truncated > 0);
  }
};

QTEST_GUILESS_MAIN(TstLinkDecoder)
#include "tst_link_decoder.moc"
