// SPDX-License-Identifier: GPL-3.0-or-later
// starcal-simdevice: plays a scenario as live-link frames over UDP, TCP or a serial line (or
// a pseudo-terminal it creates), in real time or N times faster, with faults injected.
// The frames come from the core's SimDevice; this file only paces and writes them.
//   --to udp://HOST:PORT          datagrams to HOST:PORT, one frame each
//   --to tcp://HOST:PORT          connect to a receiver listening there (retries for 10 s)
//   --to tcp://HOST:PORT?listen=1 serve one receiver on HOST:PORT (localhost by default)
//   --to serial:///dev/ttyS0      write to a serial device (raw, at its baud)
//   --to serial://pty             create a pseudo-terminal and print "pty /dev/pts/N"
// It plays an imperfect rig with a seed of its own (--seed, default live::kDefaultDeviceSeed):
// attitude offset, plan jitter, star latency, a drifting IMU clock, another start UTC.
// The report (injected fault counts, the device's truth) goes to --report FILE and to stdout as
// one JSON line.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_args.h"
#include "cli/cli_exit.h"
#include "cli/cli_scenario.h"
#include "error.h"
#include "json_util.h"
#include "link/link_url.h"
#include "simdevice/sim_device.h"
#include "simdevice/sim_table.h"
#include "simdevice_options.h"
#include "units.h"

using namespace starcal;
using cli::Args;
using cli::loadScenarioArgs;
using cli::UsageError;

namespace {

struct Sink {
  int fd = -1, listenFd = -1, ptySlave = -1;
  bool datagram = false;
  sockaddr_storage dst{};
  socklen_t dstLen = 0;
  std::string describe;

  void write(const std::uint8_t* p, std::size_t n) {
    if (datagram) {
      while (::sendto(fd, p, n, 0, reinterpret_cast<const sockaddr*>(&dst), dstLen) < 0) {
        if (errno == ENOBUFS || errno == EAGAIN || errno == EINTR) {
          std::this_thread::sleep_for(std::chrono::microseconds(50));
          continue;
        }
        if (errno == ECONNREFUSED) return;  // nobody listening (yet): UDP loses it
        throw InputError(std::string("udp send: ") + std::strerror(errno));
      }
      return;
    }
    while (n > 0) {
      const ssize_t w = ::write(fd, p, n);
      if (w < 0) {
        if (errno == EINTR || errno == EAGAIN) continue;
        throw InputError(std::string("write: ") + std::strerror(errno) + " (the receiver went away?)");
      }
      p += w;
      n -= static_cast<std::size_t>(w);
    }
  }

  /// One batch of frames: a datagram each over UDP, one write of them all over a stream (buf is
  /// the caller's scratch, kept between batches).
  void send(const std::vector<live::OutFrame>& frames, std::vector<std::uint8_t>& buf) {
    if (datagram) {
      for (const auto& f : frames) write(f.bytes.data(), f.bytes.size());
      return;
    }
    buf.clear();
    for (const auto& f : frames) buf.insert(buf.end(), f.bytes.begin(), f.bytes.end());
    write(buf.data(), buf.size());
  }
};

bool resolve(const std::string& host, std::uint16_t port, int type, sockaddr_storage& out, socklen_t& len) {
  addrinfo hints{}, *res = nullptr;
  hints.ai_socktype = type;
  if (::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &res) != 0 || !res) return false;
  std::memcpy(&out, res->ai_addr, res->ai_addrlen);
  len = res->ai_addrlen;
  ::freeaddrinfo(res);
  return true;
}

/// A pseudo-terminal in raw mode: its name; master and slave set (what: the option, for messages).
std::string openRawPty(const std::string& what, int& master, int& slave) {
  char name[256] = {};
  if (::openpty(&master, &slave, name, nullptr, nullptr) != 0)
    throw InputError(what + "openpty: " + std::strerror(errno));
  termios t{};
  ::tcgetattr(slave, &t);
  ::cfmakeraw(&t);
  ::tcsetattr(slave, TCSANOW, &t);
  return name;
}

Sink openSink(const std::string& to) {
  Sink s;
  if (to == "serial://pty") {
    int master = -1, slave = -1;
    const std::string name = openRawPty("", master, slave);
    s.fd = master;
    s.ptySlave = slave;  // kept open so the master never sees a hang-up before the receiver opens it
    s.describe = name;
    std::printf("pty %s\n", name.c_str());
    std::fflush(stdout);
    return s;
  }
  const link::LinkUrl u = link::parseLinkUrl(to);
  using S = link::LinkUrl::Scheme;
  if (u.scheme == S::Udp) {
    if (!resolve(u.host, u.port, SOCK_DGRAM, s.dst, s.dstLen)) throw InputError(to + ": cannot resolve " + u.host);
    s.fd = ::socket(s.dst.ss_family, SOCK_DGRAM, 0);
    int buf = 4 << 20;
    ::setsockopt(s.fd, SOL_SOCKET, SO_SNDBUF, &buf, sizeof buf);
    s.datagram = true;
    s.describe = u.toString();
    return s;
  }
  if (u.scheme == S::Tcp) {
    sockaddr_storage a{};
    socklen_t len = 0;
    if (!resolve(u.host, u.port, SOCK_STREAM, a, len)) throw InputError(to + ": cannot resolve " + u.host);
    if (u.listen) {
      s.listenFd = ::socket(a.ss_family, SOCK_STREAM, 0);
      int one = 1;
      ::setsockopt(s.listenFd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
      if (::bind(s.listenFd, reinterpret_cast<sockaddr*>(&a), len) != 0 || ::listen(s.listenFd, 1) != 0)
        throw InputError(to + ": cannot listen: " + std::strerror(errno));
      sockaddr_storage b{};
      socklen_t bl = sizeof b;
      ::getsockname(s.listenFd, reinterpret_cast<sockaddr*>(&b), &bl);
      const int port = ntohs(reinterpret_cast<sockaddr_in*>(&b)->sin_port);
      std::fprintf(stderr, "serving on tcp://%s:%d\n", u.host.c_str(), port);
      std::fflush(stderr);
      s.fd = ::accept(s.listenFd, nullptr, nullptr);
      if (s.fd < 0) throw InputError(std::string("accept: ") + std::strerror(errno));
    } else {
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (true) {
        s.fd = ::socket(a.ss_family, SOCK_STREAM, 0);
        if (::connect(s.fd, reinterpret_cast<sockaddr*>(&a), len) == 0) break;
        ::close(s.fd);
        if (std::chrono::steady_clock::now() > deadline)
          throw InputError(to + ": cannot connect: " + std::strerror(errno));
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
    int one = 1;
    ::setsockopt(s.fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    s.describe = u.toString();
    return s;
  }
  s.fd = ::open(u.device.c_str(), O_WRONLY | O_NOCTTY);
  if (s.fd < 0) throw InputError(u.device + ": cannot open: " + std::strerror(errno));
  termios t{};
  if (::tcgetattr(s.fd, &t) == 0) {
    ::cfmakeraw(&t);
    ::tcsetattr(s.fd, TCSANOW, &t);
  }
  s.describe = u.toString();
  return s;
}

std::int64_t wallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// The simulated table's end of its link: a TCP listener taking one host at a time, or a
/// pseudo-terminal; non-blocking, serviced between the device's frames.
struct TableServer {
  int listenFd = -1, fd = -1, ptySlave = -1;
  bool pty = false, everConnected = false, dropped = false;
  std::int64_t goneAt = 0;
  std::string in, describe;

  void open(const std::string& url) {
    if (url == "serial://pty") {
      int master = -1, slave = -1;
      const std::string name = openRawPty("--table-listen: ", master, slave);
      ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
      fd = master;
      ptySlave = slave;
      pty = true;
      describe = name;
      std::fprintf(stderr, "table pty %s\n", name.c_str());
      std::fflush(stderr);
      return;
    }
    const link::LinkUrl u = link::parseLinkUrl(url);
    if (u.scheme != link::LinkUrl::Scheme::Tcp)
      throw UsageError("--table-listen: expected tcp://HOST:PORT or serial://pty, got \"" + url + "\"");
    sockaddr_storage a{};
    socklen_t len = 0;
    if (!resolve(u.host.empty() ? "127.0.0.1" : u.host, u.port, SOCK_STREAM, a, len))
      throw InputError(url + ": cannot resolve " + u.host);
    listenFd = ::socket(a.ss_family, SOCK_STREAM, 0);
    int one = 1;
    ::setsockopt(listenFd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (::bind(listenFd, reinterpret_cast<sockaddr*>(&a), len) != 0 || ::listen(listenFd, 1) != 0)
      throw InputError("--table-listen " + url + ": cannot listen: " + std::strerror(errno));
    ::fcntl(listenFd, F_SETFL, ::fcntl(listenFd, F_GETFL) | O_NONBLOCK);
    sockaddr_storage b{};
    socklen_t bl = sizeof b;
    ::getsockname(listenFd, reinterpret_cast<sockaddr*>(&b), &bl);
    const int port = ntohs(reinterpret_cast<sockaddr_in*>(&b)->sin_port);
    describe = "tcp://" + (u.host.empty() ? std::string("127.0.0.1") : u.host) + ":" + std::to_string(port);
    std::fprintf(stderr, "table serving on %s\n", describe.c_str());
    std::fflush(stderr);
  }

  bool connected() const { return fd >= 0 && !dropped; }

  void closeClient(live::SimTable& t, std::int64_t now) {
    if (fd >= 0 && !pty) ::close(fd);
    if (!pty) fd = -1;
    goneAt = now;
    t.clientGone(now);
  }

  /// Accepts, reads the command lines and answers them.
  void service(live::SimTable& t) {
    const std::int64_t now = wallNs();
    if (dropped) return;
    if (t.dropLink()) {  // the injected fault: the link goes and stays gone
      dropped = true;
      if (fd >= 0) ::close(fd);
      if (listenFd >= 0) ::close(listenFd);
      fd = listenFd = -1;
      if (ptySlave >= 0) ::close(ptySlave);
      ptySlave = -1;
      goneAt = now;
      t.clientGone(now);
      return;
    }
    if (fd < 0 && listenFd >= 0) {
      const int c = ::accept(listenFd, nullptr, nullptr);
      if (c >= 0) {
        ::fcntl(c, F_SETFL, ::fcntl(c, F_GETFL) | O_NONBLOCK);
        int one = 1;
        ::setsockopt(c, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        fd = c;
        everConnected = true;
        in.clear();
        t.clientConnected(now);
      }
    }
    if (fd < 0) return;
    char buf[4096];
    while (true) {
      const ssize_t r = ::read(fd, buf, sizeof buf);
      if (r > 0) {
        if (pty && !everConnected) {
          everConnected = true;
          t.clientConnected(now);
        }
        for (ssize_t i = 0; i < r; ++i) {
          if (buf[i] == '\n') {
            std::string line = in;
            in.clear();
            if (!line.empty() && line.back() == '\r') line.pop_back();
            const std::string reply = t.command(line, wallNs()) + "\n";
            std::size_t off = 0;
            while (off < reply.size()) {
              const ssize_t w = ::write(fd, reply.data() + off, reply.size() - off);
              if (w < 0 && (errno == EAGAIN || errno == EINTR)) {
                std::this_thread::sleep_for(std::chrono::microseconds(100));
                continue;
              }
              if (w <= 0) break;
              off += static_cast<std::size_t>(w);
            }
          } else if (in.size() < 4096) {
            in += buf[i];
          }
        }
        continue;
      }
      if (r == 0 || (errno != EAGAIN && errno != EINTR)) {
        if (!pty) closeClient(t, now);  // the host closed the link (a pty's EIO: no host on it yet)
      }
      break;
    }
  }
};

/// starcal-simdevice --table-listen: the device follows the simulated table; frames are paced at
/// --speed (default real time), the table's link is serviced between them.
int runWithTable(const Args& a, const Scenario& sc, live::SimDeviceOptions o, std::uint64_t deviceSeed) {
  live::SimTableOptions to;
  to.cfg = sc.table ? *sc.table : table::TableConfig::defaults();
  to.readNoise = a.real("--table-noise", 0.2) * units::kArcsec;
  to.watchdog = a.real("--table-watchdog", 500.0) * 1e-3;
  to.interlockClosed = a.has("--table-interlock-closed");
  to.seed = Rng::deriveSeed(deviceSeed, 301);
  if (a.has("--table-fault")) {
    std::string spec = a.get("--table-fault");
    std::size_t pos = 0;
    while (pos <= spec.size()) {
      const std::size_t c = spec.find(',', pos);
      const std::string item = spec.substr(pos, c == std::string::npos ? std::string::npos : c - pos);
      try {
        to.faults.push_back(live::parseSimTableFault(item));
      } catch (const InputError& e) {
        throw UsageError(e.what());
      }
      if (c == std::string::npos) break;
      pos = c + 1;
    }
  }
  const double speed = a.has("--speed") && a.real("--speed", 0.0) > 0 ? a.real("--speed", 1.0) : 1.0;
  const double maxSim = a.real("--duration", 0.0);
  live::SimTable table(to);
  o.motion = &table;
  live::SimDevice dev(sc, deviceSeed, o);
  TableServer srv;
  srv.open(a.get("--table-listen"));
  Sink sink = openSink(a.get("--to"));
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<live::OutFrame> frames;
  std::vector<std::uint8_t> buf;
  bool deviceUp = true, deviceDropped = false;
  std::int64_t deviceDropWall = 0, deviceGoneWall = 0;
  std::string end = "";
  auto printLog = [&] {
    for (const auto& l : table.takeLog()) std::fprintf(stderr, "simtable: %s\n", l.c_str());
    std::fflush(stderr);
  };
  while (end.empty()) {
    srv.service(table);
    table.poll(wallNs());
    table.setWall(wallNs());
    if (!dev.next(frames)) break;
    if (!frames.empty()) {
      const auto due = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(frames.front().t / speed));
      while (std::chrono::steady_clock::now() < due) {
        srv.service(table);
        table.poll(wallNs());
        std::this_thread::sleep_for(std::chrono::microseconds(300));
      }
    }
    printLog();
    if (deviceUp && table.dropDeviceLink() && !deviceDropped) {
      deviceDropped = true;
      deviceUp = false;
      deviceDropWall = wallNs();
      if (!sink.datagram) ::shutdown(sink.fd, SHUT_RDWR);
      ::close(sink.fd);
      std::fprintf(stderr, "simdevice: device link dropped (injected) at %.3f s\n", table.time());
    }
    if (deviceUp) {
      try {
        sink.send(frames, buf);
      } catch (const InputError&) {
        deviceUp = false;  // the receiver went away
        deviceGoneWall = wallNs();
        std::fprintf(stderr, "simdevice: the receiver went away at %.3f s\n", table.time());
      }
    }
    frames.clear();
    const std::int64_t now = wallNs();
    // The end: the host gone from both links (or from the table's for 2 s after it had been there),
    // or the simulated duration.
    const bool tableGone = !srv.connected() && (srv.everConnected || srv.dropped) && srv.goneAt > 0;
    if (maxSim > 0 && table.time() >= maxSim)
      end = "duration reached";
    else if (!deviceUp && (tableGone || !srv.everConnected) &&
             now - std::max(deviceGoneWall, deviceDropWall) > 300'000'000)
      end = "the receiver is gone";
    else if (tableGone && now - srv.goneAt > 2'000'000'000LL && (!srv.dropped || !deviceUp))
      end = "the table's host is gone";
  }
  printLog();
  if (deviceUp) {
    if (!sink.datagram) ::shutdown(sink.fd, SHUT_WR);
    ::close(sink.fd);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json rep = {
      {"to", sink.describe},
      {"scenario", sc.name},
      {"seed", deviceSeed},
      {"simulated_s", table.time()},
      {"wall_s", wall},
      {"speed", speed},
      {"end", end},
      {"injected", dev.injected().toJson()},
      {"truth", dev.truthJson()},
      {"table_listen", srv.describe},
      {"device_link",
       {{"dropped_wall_ns", deviceDropped ? nlohmann::json(deviceDropWall) : nlohmann::json(nullptr)},
        {"receiver_gone_wall_ns", deviceGoneWall ? nlohmann::json(deviceGoneWall) : nlohmann::json(nullptr)}}},
      {"table", table.report()}};
  if (a.has("--report")) jsonu::writeFileAtomic(a.get("--report"), rep.dump(2) + "\n");
  std::printf("%s\n", rep.dump().c_str());
  return 0;
}

int run(const std::vector<std::string>& args) {
  // The declared options (simdevice_options.h): kinds, shapes and ranges are checked here.
  const Args a = cli::argsFor(cli::simDeviceCommand(), args);
  if (!a.positional().empty()) throw UsageError("unexpected argument \"" + a.positional().front() + "\"");
  if (!a.has("--to")) throw UsageError("--to URL is required");
  Scenario sc = loadScenarioArgs(a);
  // The receiver rebuilds the scenario from its JSON; do the same so both simulate the same numbers.
  sc = Scenario::fromJson(sc.toJson(), "scenario");
  live::SimDeviceOptions o;
  o.batch = static_cast<int>(a.integer("--batch", o.batch));
  o.sendTruth = !a.has("--no-truth");
  o.faults.drop = a.real("--drop", 0.0);
  o.faults.duplicate = a.real("--duplicate", 0.0);
  o.faults.reorder = a.real("--reorder", 0.0);
  o.faults.corrupt = a.real("--corrupt", 0.0);
  o.faults.badStars = a.real("--bad-stars", 0.0);
  if (a.has("--mirror-axis")) {
    const std::string ax = a.get("--mirror-axis");
    if (ax == "x" || ax == "X")
      o.faults.mirrorAxis = 0;
    else if (ax == "y" || ax == "Y")
      o.faults.mirrorAxis = 1;
    else if (ax == "z" || ax == "Z")
      o.faults.mirrorAxis = 2;
    else
      throw UsageError("--mirror-axis: expected x, y or z, got \"" + ax + "\"");
  }
  if (a.has("--clock-jump")) o.faults.clockJump = a.real("--clock-jump", 0.0);
  o.faults.seed = static_cast<std::uint64_t>(a.integer("--fault-seed", static_cast<long long>(o.faults.seed)));
  o.sendTimeSync = !a.has("--no-time-sync");
  if (a.has("--star-clock-offset") || a.has("--star-clock-drift") || a.has("--star-source")) {
    o.starClock.separate = true;
    o.starClock.offset = a.real("--star-clock-offset", 0.0);
    o.starClock.driftPpm = a.real("--star-clock-drift", 0.0);
    o.starClock.starSourceId = static_cast<std::uint8_t>(a.integer("--star-source", o.starClock.starSourceId));
    if (o.starClock.starSourceId == o.sourceId)
      throw UsageError("--star-source: must differ from the IMU's source id 1");
  }
  if (a.has("--attitude-offset")) {
    const auto v = a.reals("--attitude-offset");
    o.rig.attitudeOffset = Euler{v[0] * units::kDeg, v[1] * units::kDeg, v[2] * units::kDeg};
  }
  if (a.has("--plan-jitter")) {
    const auto v = a.reals("--plan-jitter");
    o.rig.jitterAngle = v[0] * units::kDeg;
    o.rig.jitterStart = v[1];
  }
  if (a.has("--star-latency")) o.starLatency = a.real("--star-latency", 0.0) * 1e-3;
  if (a.has("--star-output")) {
    const std::string v = a.get("--star-output");
    if (v == "vectors")
      o.starOutput = live::StarOutput::Vectors;
    else if (v == "attitude")
      o.starOutput = live::StarOutput::Attitude;
    else
      throw UsageError("--star-output: expected vectors or attitude, got \"" + v + "\"");
  }
  if (a.has("--star-time-offset")) o.starTimeOffset = a.real("--star-time-offset", 0.0) * 1e-3;
  if (a.has("--star-max-rate")) o.starMaxRate = a.real("--star-max-rate", 0.0) * units::kDeg;
  if (a.has("--imu-clock-ppm")) o.imuClockPpm = a.real("--imu-clock-ppm", 0.0);
  if (a.has("--start-utc")) {
    const std::string utc = a.get("--start-utc");
    try {
      double u1 = 0, u2 = 0;
      parseUtc(utc, u1, u2, "--start-utc");
    } catch (const InputError& e) {
      throw UsageError(e.what());  // "--start-utc: expected a UTC time YYYY-MM-DDTHH:MM:SS[.fff]Z, got ..."
    }
    o.rig.startUtc = utc;
  }
  // The device's own seed: --seed N, else a fixed default of the device (never the receiver's).
  const std::uint64_t deviceSeed = a.has("--seed") ? sc.seed : live::kDefaultDeviceSeed;
  const double speed = a.real("--speed", 0.0);
  std::signal(SIGPIPE, SIG_IGN);
  if (a.has("--table-listen")) return runWithTable(a, sc, o, deviceSeed);
  for (const char* opt :
       {"--table-fault", "--table-noise", "--table-watchdog", "--table-interlock-closed", "--duration"})
    if (a.has(opt)) throw UsageError(std::string(opt) + " needs --table-listen URL");
  live::SimDevice dev(sc, deviceSeed, o);
  Sink sink = openSink(a.get("--to"));
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<live::OutFrame> frames;
  std::vector<std::uint8_t> buf;
  while (dev.next(frames)) {
    if (speed > 0 && speed < 1e9 && !frames.empty()) {
      const auto due = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(frames.front().t / speed));
      std::this_thread::sleep_until(due);
    }
    sink.send(frames, buf);
    frames.clear();
  }
  if (sink.ptySlave >= 0) {  // let the receiver drain the pty before the hang-up
    for (int i = 0; i < 200; ++i) {
      int pending = 0;
      if (::ioctl(sink.fd, TIOCOUTQ, &pending) == 0 && pending == 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  if (!sink.datagram) ::shutdown(sink.fd, SHUT_WR);
  ::close(sink.fd);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json rep = {{"to", sink.describe},           {"scenario", sc.name}, {"seed", deviceSeed},
                        {"simulated_s", dev.duration()}, {"wall_s", wall},      {"injected", dev.injected().toJson()},
                        {"truth", dev.truthJson()}};
  if (a.has("--report")) jsonu::writeFileAtomic(a.get("--report"), rep.dump(2) + "\n");
  std::printf("%s\n", rep.dump().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  const cli::CommandSpec spec = cli::simDeviceCommand();
  const std::string usage = spec.usage + "\nstarcal-simdevice --help: every option, its unit, range and default\n";
  if (args.empty() || args[0] == "-h") {  // the generated help (cli_args.h)
    std::fputs(cli::optionsHelp(spec.usage, spec.options).c_str(), args.empty() ? stderr : stdout);
    return args.empty() ? cli::kExitUsage : cli::kExitOk;
  }
  return starcal::cli::runMapped("starcal-simdevice", usage.c_str(), [&] { return run(args); });
}
