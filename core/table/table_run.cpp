// SPDX-License-Identifier: GPL-3.0-or-later
#include "table/table_run.h"

#include "table/table_record.h"

namespace starcal::table {

TableRun::TableRun(live::LivePipeline& pipe, std::unique_ptr<TableCodec> codec, const TableConfig& cfg,
                   TableProgram prog, ExecutorOptions xo, SessionOptions so)
    : pipe_(pipe), session_(std::move(codec), cfg, so), exec_(std::move(prog), xo) {}

void TableRun::process(std::int64_t now_ns) {
  session_.tick(now_ns);
  for (const TableReading& r : session_.takeReadings()) {
    const auto b = encodeReading(r);
    pipe_.apply(live::RecordKind::Table, r.host_ns, b.data(), b.size());
  }
  const double dataTime = pipe_.dataTime();
  for (const SessionEvent& e : session_.takeEvents()) exec_.onSessionEvent(e, session_, dataTime, now_ns);
  exec_.step(session_, dataTime, now_ns);
  session_.tick(now_ns);
  for (const std::string& line : session_.takeSentLines()) {
    const auto b = encodeCommand(line);
    pipe_.apply(live::RecordKind::Table, now_ns, b.data(), b.size());
  }
  for (const nlohmann::json& e : exec_.takeEvents()) {
    const auto b = encodeEvent(e);
    pipe_.apply(live::RecordKind::Table, now_ns, b.data(), b.size());
  }
}

void TableRun::feed(const char* p, std::size_t n, std::int64_t rx_ns) {
  session_.feed(p, n, rx_ns);
  process(rx_ns);
}

void TableRun::tick(std::int64_t now_ns) { process(now_ns); }

void TableRun::linkClosed(std::int64_t now_ns, const std::string& why) {
  session_.linkClosed(now_ns, why);
  process(now_ns);
}

void TableRun::linkOpened(std::int64_t now_ns) {
  session_.linkOpened(now_ns);
  process(now_ns);
}

void TableRun::stop(std::int64_t now_ns, const std::string& cause, bool byOperator) {
  exec_.stop(session_, cause, byOperator, pipe_.dataTime(), now_ns);
  process(now_ns);
}

void TableRun::appendTurn(const Vec3& axis, double angle, double rate, double dwell, const std::string& label,
                          std::int64_t now_ns) {
  exec_.append(compileTurn(axis, angle, rate, dwell, session_.config(), exec_.angles(), label));
  process(now_ns);
}

}  // namespace starcal::table
