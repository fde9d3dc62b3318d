// The trace tables that `tactus trace export`, `tactus plot` and the Python module share
// (tools/tactus/trace_table.h): typed columns with their exact bytes, text, lists, how a
// trace ended, and the refusals of what no table holds, each with its exact text.
#include "tools/tactus/trace_table.h"

#include <gtest/gtest.h>

#include <cstring>

#include "components/kernel/error.h"
#include "tests/support/run_helpers.h"
#include "tools/tactus/trace_export.h"

namespace tactus::cli {
namespace {

constexpr uint64_t kBig = (uint64_t{1} << 53) + 1;  // not a double

// Port 0 `a.s`: {n: u64, k: i8, on: bool, x: f32}; port 1 `a.t`: {name: str, v: [i16]};
// port 2 `a.nest` (if `nest`): [{w: [f64]}]. Two instants at 1 and 2 ms; a.nest only at the
// first. `extra`: a stray byte after a.s's second value. `end`: 'E', 'X' or nothing (cut off).
std::string typed_trace(const std::string& name, char end = 'E', bool extra = false,
                        bool nest = true) {
  const std::string path = test::temp_path(name);
  TraceHeader h;
  h.schedule_file = "s.yaml";
  h.ports.push_back({"a.s", "t.S", "{n: u64, k: i8, on: bool, x: f32}", "", ""});
  h.ports.push_back({"a.t", "t.T", "{name: str, v: [i16]}", "", ""});
  if (nest) h.ports.push_back({"a.nest", "t.N", "[{w: [f64]}]", "", ""});
  TraceWriter w(path, h);
  for (int i = 1; i <= 2; ++i) {
    w.begin(Time{i * 1'000'000});
    Bytes s, t, n;
    ByteWriter bs(s);
    bs.u64(kBig + static_cast<uint64_t>(i));
    bs.u8(static_cast<uint8_t>(int8_t{-3} * i));
    bs.u8(i == 1 ? 1 : 0);
    bs.le(std::bit_cast<uint32_t>(0.1f * static_cast<float>(i)));
    if (extra && i == 2) bs.u8(7);
    w.value(0, s.data(), static_cast<uint32_t>(s.size()));
    ByteWriter bt(t);
    bt.str(i == 1 ? "one" : "two");
    bt.u32(static_cast<uint32_t>(i));
    for (int k = 0; k < i; ++k) bt.le(static_cast<uint16_t>(int16_t(-100 * (k + 1))));
    w.value(1, t.data(), static_cast<uint32_t>(t.size()));
    if (nest && i == 1) {
      ByteWriter bn(n);
      bn.u32(1);
      bn.u32(1);
      bn.f64(2.5);
      w.value(2, n.data(), static_cast<uint32_t>(n.size()));
    }
    w.end();
  }
  if (end == 'E') w.finish(9, 2);
  if (end == 'X') w.stop("on a signal");
  return path;
}

TableRequest python_like() {
  TableRequest r;
  r.text = true;
  r.refuse = [](const TracePort& p, bool nested, const std::string& path) {
    return p.name + (nested ? " nested at '" : " text at '") + path + "'";
  };
  return r;
}

template <class T>
T at(const Column& c, size_t row) {
  T v;
  EXPECT_EQ(c.size, sizeof(T));
  std::memcpy(&v, c.bytes.data() + row * sizeof(T), sizeof(T));
  return v;
}

TEST(TraceTable, TypedColumnsKeepTheirBytesAndTextIsHeld) {
  TableRequest r = python_like();
  r.ports = {"a.s", "a.t"};
  const TraceTables t = read_tables(typed_trace("typed.trace"), r);
  ASSERT_EQ(t.ports.size(), 2u);
  EXPECT_EQ(t.selected, (std::vector<int>{0, 1, -1}));
  EXPECT_EQ(t.instants_ns, (std::vector<int64_t>{1'000'000, 2'000'000}));
  ASSERT_TRUE(t.footer);
  EXPECT_EQ(t.footer->digest, 9u);
  EXPECT_FALSE(t.fault);
  const PortTable& s = t.ports[0];
  ASSERT_EQ(s.fixed.size(), 4u);
  EXPECT_EQ(s.fixed[0].name, "n");
  EXPECT_EQ(s.fixed[0].scalar, "u64");
  EXPECT_EQ(at<uint64_t>(s.fixed[0], 1), kBig + 2);  // exact, which a double is not
  EXPECT_EQ(s.fixed[0].number(1), static_cast<double>(kBig + 2));
  EXPECT_EQ(at<int8_t>(s.fixed[1], 1), -6);
  EXPECT_EQ(s.fixed[1].number(1), -6.0);
  EXPECT_EQ(s.fixed[2].number(0), 1.0);
  EXPECT_EQ(s.fixed[3].number(1), static_cast<double>(0.2f));
  const PortTable& tx = t.ports[1];
  ASSERT_EQ(tx.fixed.size(), 1u);
  EXPECT_EQ(tx.fixed[0].scalar, "");
  EXPECT_EQ(tx.fixed[0].text, (std::vector<std::string>{"one", "two"}));
  ASSERT_EQ(tx.lists.size(), 1u);
  const ListTable& v = tx.lists[0];
  EXPECT_EQ(v.path, "v");
  EXPECT_EQ(v.length, (std::vector<uint32_t>{1, 2}));
  EXPECT_EQ(v.time_ns, (std::vector<int64_t>{1'000'000, 2'000'000, 2'000'000}));
  EXPECT_EQ(v.index, (std::vector<uint32_t>{0, 0, 1}));
  ASSERT_EQ(v.leaves.size(), 1u);
  EXPECT_EQ(v.leaves[0].name, "");
  EXPECT_EQ(at<int16_t>(v.leaves[0], 2), -200);
  EXPECT_EQ(v.element_name(1, 0), "v[1]");
}

// The text of the exception E that reading `file` with `request` throws ("" if none).
template <class E, class Request>
std::string error_of(const std::string& file, const Request& request) {
  try {
    read_tables(file, request);
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

using Ports = std::vector<std::string>;

TEST(TraceTable, WhatNoTableHoldsIsRefusedByTheCallersText) {
  const std::string file = typed_trace("refused.trace");
  EXPECT_EQ(error_of<SpecError>(file, python_like()), "a.nest nested at 'w'");
  EXPECT_EQ(error_of<SpecError>(file, Ports{"a.t"}),
            "port a.t (schema {name: str, v: [i16]}) holds text at 'name', which no table of "
            "trace export or plot holds; leave it out with --ports");
  EXPECT_EQ(error_of<SpecError>(file, Ports{"a.nest"}),
            "port a.nest (schema [{w: [f64]}]) holds a list inside a list at 'w', which no "
            "table of trace export or plot holds; leave it out with --ports");
  EXPECT_EQ(error_of<SpecError>(file, Ports{"a.s", "b.x"}),
            "--ports: 'b.x' is not in " + file + "; it holds: a.s, a.t, a.nest");
}

TEST(TraceTable, AValueLongerThanItsSchemaIsRefused) {
  const std::string file = typed_trace("extra.trace", 'E', true, false);
  EXPECT_EQ(error_of<DecodeError>(file, python_like()),
            "1 bytes after the value of a.s at 2000000 ns in " + file);
  EXPECT_EQ(error_of<SpecError>(file, Ports{"a.s"}),
            file +
                ": a value does not match its port's schema: 1 bytes after the value of a.s "
                "at 2000000 ns in " +
                file);
}

TEST(TraceTable, HowTheTraceEndedIsKept) {
  const TraceTables stopped =
      read_tables(typed_trace("stopped.trace", 'X', false, false), python_like());
  EXPECT_FALSE(stopped.footer);
  EXPECT_EQ(stopped.fault, std::optional<std::string>("on a signal"));
  EXPECT_EQ(stopped.instants_ns.size(), 2u);
  const TraceTables cut = read_tables(typed_trace("cut.trace", 0, false, false), python_like());
  EXPECT_FALSE(cut.footer);
  EXPECT_FALSE(cut.fault);
  EXPECT_TRUE(cut.cut_off);
}

// The wide CSV of the typed port, exactly (as `tactus trace export --csv` wrote it before the
// tables became typed).
TEST(TraceTable, TheCsvOfTypedColumns) {
  const std::string file = typed_trace("csv.trace");
  const std::string out = test::temp_path("typed.csv");
  write_csv(read_tables(file, Ports{"a.s"}), false, file, out);
  EXPECT_EQ(test::file_text(out),
            "t_s,a.s.n,a.s.k,a.s.on,a.s.x\n"
            "0.001,9007199254740994,-3,1,0.10000000149011612\n"
            "0.002,9007199254740996,-6,0,0.20000000298023224\n");
}

}  // namespace
}  // namespace tactus::cli
