/* test_msg_decode.c - io/msg_decode reads both message versions: a v1 encoding (lcmtypes/
 * legacy/) of every type decodes as the v2 message with instance "" (and, for state_t, no
 * counters), field for field; v2 decodes as itself; trailing bytes after a v1 encoding do
 * not leak into the counters; a wrong fingerprint or a damaged v1 encoding is refused with
 * a reason.  Also the named counters of a state (io/state_msg.h). */
#include <stdlib.h>
#include <string.h>

#include "epi_control_v1_t.h"
#include "epi_params_v1_t.h"
#include "epi_reply_v1_t.h"
#include "epi_state_v1_t.h"
#include "msg_decode.h"
#include "state_msg.h"
#include "testlib.h"

static void control_and_reply(void)
{
  unsigned char buf[2048];
  char err[300];
  int ver = 0;
  epi_control_v1_t c1 = {11, "run-a", 2, 3, "cli", "set", "params.K", "0.3", 4, "/tmp/x"};
  int len = epi_control_v1_t_encode(buf, 0, sizeof buf, &c1);
  epi_control_t c;
  if (CHECK(epi_msg_decode_control(buf, (size_t)len, &c, &ver, err, sizeof err) == 0,
            "v1 control decodes (%s)", err)) {
    CHECK_EQ_INT(ver, 1, "control: version 1");
    CHECK(c.utime == 11 && !strcmp(c.run_id, "run-a") && !strcmp(c.instance, "") &&
              c.seq == 2 && c.request_id == 3 && !strcmp(c.client, "cli") &&
              !strcmp(c.command, "set") && !strcmp(c.name, "params.K") &&
              !strcmp(c.value, "0.3") && c.count == 4 && !strcmp(c.path, "/tmp/x"),
          "control: every v1 field, instance empty");
    epi_control_t_decode_cleanup(&c);
  }
  epi_control_t c2 = {12, "run-b", "00ff00ff00ff00ff", 5, 6, "me", "get", "", "", 0, ""};
  len = epi_control_t_encode(buf, 0, sizeof buf, &c2);
  if (CHECK(epi_msg_decode_control(buf, (size_t)len, &c, &ver, err, sizeof err) == 0,
            "v2 control decodes (%s)", err)) {
    CHECK(ver == 2 && !strcmp(c.instance, "00ff00ff00ff00ff") && c.seq == 5,
          "control: v2 as itself");
    epi_control_t_decode_cleanup(&c);
  }
  buf[3] ^= 0x10;
  CHECK(epi_msg_decode_control(buf, (size_t)len, &c, &ver, err, sizeof err) != 0,
        "wrong fingerprint refused");
  CHECK_STR(err, "fingerprint", "the reason names the fingerprint");
  CHECK_STR(err, "version 1", "and both versions");

  char *names[] = {"a", "params.K"};
  double vals[] = {1, 2};
  epi_reply_v1_t r1 = {1, "run", 2, 3, "cli", 1, "ok", 4, 5, 1, 2, names, vals};
  len = epi_reply_v1_t_encode(buf, 0, sizeof buf, &r1);
  epi_reply_t r;
  if (CHECK(epi_msg_decode_reply(buf, (size_t)len, &r, &ver, err, sizeof err) == 0,
            "v1 reply decodes (%s)", err)) {
    CHECK(ver == 1 && !strcmp(r.instance, "") && r.seq == 2 && r.request_id == 3 && r.ok == 1 &&
              !strcmp(r.reason, "ok") && r.revision == 4 && r.cycle == 5 && r.paused == 1 &&
              r.n == 2 && !strcmp(r.name[1], "params.K") && r.value[1] == 2.0,
          "reply: every v1 field");
    epi_reply_t_decode_cleanup(&r);
  }
  /* a damaged v1 encoding is refused by the v1 layout, not handed on */
  buf[8 + 8 + 3] = 0x7f;
  CHECK(epi_msg_decode_reply(buf, (size_t)len, &r, &ver, err, sizeof err) != 0,
        "damaged v1 reply refused");
  CHECK_STR(err, "version 1", "the reason says which version was checked");
}

static void params(void)
{
  unsigned char buf[2048];
  char err[300];
  int ver = 0;
  char *names[] = {"params.K", "params.chi"};
  double vals[] = {0.45, 0.005};
  epi_params_v1_t p1 = {1, "run", 2, 300, 4, 2, names, vals, "scene: {}\n"};
  int len = epi_params_v1_t_encode(buf, 0, sizeof buf, &p1);
  epi_params_t p;
  if (CHECK(epi_msg_decode_params(buf, (size_t)len, &p, &ver, err, sizeof err) == 0,
            "v1 params decodes (%s)", err)) {
    CHECK(ver == 1 && !strcmp(p.instance, "") && p.cycle == 300 && p.revision == 4 &&
              p.n == 2 && !strcmp(p.name[1], "params.chi") && p.value[1] == 0.005 &&
              !strcmp(p.config_yaml, "scene: {}\n"),
          "params: every v1 field");
    epi_params_t_decode_cleanup(&p);
  }
}

static void state(void)
{
  unsigned char buf[4096];
  char err[300];
  int ver = 0;
  double vx[3] = {0, 1, 0}, vy[3] = {0, 0, 1}, d1[1] = {0.5};
  int16_t cn[1] = {3};
  int32_t off[1] = {0}, ring[3] = {0, 1, 2};
  float contour[3] = {1, 2, 3};
  epi_state_v1_t s1;
  memset(&s1, 0, sizeof s1);
  s1.utime = 99, s1.run_id = "run", s1.seq = 7, s1.cycle = 140, s1.param_revision = 2;
  s1.boundary = 2, s1.box_lx = 3, s1.box_ly = 4, s1.energy = -1.5, s1.height = 0.9;
  s1.nv = 3, s1.vx = vx, s1.vy = vy;
  s1.nc = 1, s1.ring_len = 3, s1.cell_nv = cn, s1.ring_offset = off, s1.ring = ring;
  s1.apical_x = s1.apical_y = s1.area = s1.perimeter = s1.cell_energy = s1.J = s1.K = d1;
  s1.nb = 1, s1.basal_x = s1.basal_y = s1.traction_x = s1.traction_y = d1;
  s1.m = 3, s1.ncontour = 3, s1.contour = contour;
  int len = epi_state_v1_t_encode(buf, 0, sizeof buf, &s1);
  /* trailing bytes (LCM's decoders ignore them): must not become counters */
  memset(buf + len, 0x11, 12);
  epi_state_t s;
  if (CHECK(epi_msg_decode_state(buf, (size_t)len + 12, &s, &ver, err, sizeof err) == 0,
            "v1 state decodes (%s)", err)) {
    CHECK(ver == 1 && s.utime == 99 && !strcmp(s.run_id, "run") && !strcmp(s.instance, "") &&
              s.seq == 7 && s.cycle == 140 && s.param_revision == 2 && s.boundary == 2 &&
              s.box_lx == 3 && s.box_ly == 4 && s.energy == -1.5 && s.height == 0.9,
          "state: the v1 header");
    CHECK(s.nv == 3 && s.vx[1] == 1 && s.vy[2] == 1 && s.nc == 1 && s.ring[2] == 2 &&
              s.cell_nv[0] == 3 && s.K[0] == 0.5 && s.nb == 1 && s.traction_y[0] == 0.5 &&
              s.m == 3 && s.ncontour == 3 && s.contour[2] == 3.0f,
          "state: the v1 arrays");
    CHECK_EQ_INT(s.ncounter, 0, "state: no counters in v1");
    int64_t v;
    CHECK(epi_state_msg_counter(&s, "mc.accepted.split", &v) != 0, "no counter by name");
    epi_state_t_decode_cleanup(&s);
  }
  /* v2 with the MC counters, by name */
  epi_state_t s2;
  memset(&s2, 0, sizeof s2);
  s2.run_id = "run", s2.instance = "abc";
  s2.nv = 3, s2.vx = vx, s2.vy = vy;
  s2.nc = 1, s2.ring_len = 3, s2.cell_nv = cn, s2.ring_offset = off, s2.ring = ring;
  s2.apical_x = s2.apical_y = s2.area = s2.perimeter = s2.cell_energy = s2.J = s2.K = d1;
  epi_mc_stats st;
  memset(&st, 0, sizeof st);
  st.attempted[EPI_MOVE_SPLIT] = 1000, st.accepted[EPI_MOVE_SPLIT] = 17;
  st.accepted[EPI_MOVE_COLLAPSE] = 5, st.invalid[EPI_MOVE_DISPLACE] = 3;
  if (!CHECK(epi_state_msg_set_counters(&s2, &st, 0) == 0, "counters set")) return;
  len = epi_state_t_encode(buf, 0, sizeof buf, &s2);
  if (CHECK(epi_msg_decode_state(buf, (size_t)len, &s, &ver, err, sizeof err) == 0,
            "v2 state decodes (%s)", err)) {
    int64_t a = -1, b = -1, c = -1, d = -1;
    CHECK(ver == 2 && !strcmp(s.instance, "abc"), "state: v2 as itself");
    CHECK_EQ_INT(s.ncounter, EPI_MC_NCOUNTERS + 1, "every counter sent, and seq_first");
    CHECK(epi_state_msg_counter(&s, "mc.attempted.split", &a) == 0 && a == 1000 &&
              epi_state_msg_counter(&s, "mc.accepted.split", &b) == 0 && b == 17 &&
              epi_state_msg_counter(&s, "mc.accepted.collapse", &c) == 0 && c == 5 &&
              epi_state_msg_counter(&s, "mc.invalid.displace", &d) == 0 && d == 3,
          "counters by name: %lld %lld %lld %lld", (long long)a, (long long)b, (long long)c,
          (long long)d);
    CHECK(epi_state_msg_counter(&s, "mc.nonsense", &a) != 0, "unknown name: none");
    epi_state_t_decode_cleanup(&s);
  }
  free(s2.counter_name);
  free(s2.counter);
}

int main(void)
{
  control_and_reply();
  params();
  state();
  return testlib_summary();
}
