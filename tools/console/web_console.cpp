#include "web_console.hpp"

#include <httplib.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "console_core.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/error.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/signed_lineage.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/topics.hpp"
#include "web_console_core.hpp"

namespace groundcell::console {

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

constexpr const char* kCookie = "gc_session";

std::string SessionOf(const httplib::Request& req) {
  const std::string cookies = req.get_header_value("Cookie");
  const std::string key = std::string(kCookie) + "=";
  size_t at = 0;
  while ((at = cookies.find(key, at)) != std::string::npos) {
    if (at == 0 || cookies[at - 1] == ' ' || cookies[at - 1] == ';') {
      const size_t b = at + key.size();
      return cookies.substr(b, cookies.find(';', b) - b);
    }
    at += key.size();
  }
  return "";
}

void Json(httplib::Response& res, int status, const nlohmann::json& j) {
  res.status = status;
  res.set_content(j.dump(), "application/json");
}

void Refuse(httplib::Response& res, Refusal r, const std::string& detail) {
  Json(res, RefusalStatus(r), {{"refused", RefusalName(r)}, {"detail", detail}});
}

/** The JSON body of a POST, or nullopt (and a 400) when it is not a JSON object. */
std::optional<nlohmann::json> Body(const httplib::Request& req, httplib::Response& res) {
  // a JSON content type cannot be sent cross-site without a CORS preflight, which this server never grants
  if (req.get_header_value("Content-Type").rfind("application/json", 0) != 0) {
    Json(res, 415, {{"refused", "bad_request"}, {"detail", "send application/json"}});
    return std::nullopt;
  }
  auto j = nlohmann::json::parse(req.body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    Json(res, 400, {{"refused", "bad_request"}, {"detail", "the body is not a JSON object"}});
    return std::nullopt;
  }
  return j;
}

std::string Str(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : "";
}

std::optional<uint64_t> IdOf(const std::string& s) {
  if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  try {
    return std::stoull(s);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

int RunWebConsole(const WebConsoleOptions& o) {
  ApproverTokens tokens;
  try {
    tokens = ApproverTokens::Load(o.token_file, o.approvers);
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell console: %s\n", e.what());
    return 2;
  }
  if (tokens.size() == 0) {
    std::fprintf(stderr, "groundcell console: %s: no approver has a token (add one with `groundcell token NAME`)\n",
                 o.token_file.c_str());
    return 2;
  }

  httplib::Server svr;
  svr.new_task_queue = [] { return new httplib::ThreadPool(24); };  // each open queue holds one
  int port = o.port;
  if (port == 0) {
    port = svr.bind_to_any_port(o.bind);
  } else if (!svr.bind_to_port(o.bind, port)) {
    port = -1;
  }
  if (port < 0) {
    std::fprintf(stderr, "groundcell console: cannot listen on %s:%d (in use, or not an address of this host)\n",
                 o.bind.c_str(), o.port);
    return 1;
  }
  const std::string name = o.name.empty() ? "web-" + std::to_string(port) : o.name;

  std::mutex mu;
  std::condition_variable changed;
  WebConsoleBook book(name, std::move(tokens));

  std::unique_ptr<FastDdsBus> bus;
  Writer<groundcell::ApprovalDecision> decisions;
  std::unique_ptr<LineageAuthority> signer;
  Subscription requests, audits;
  try {
    bus = std::make_unique<FastDdsBus>(
        FastDdsBusOptions{o.domain, o.qos_file, "groundcell.participant", "console-" + name, nullptr, false, nullptr,
                          o.security});
    decisions = bus->Advertise(topics::kApprovalDecision);
    signer = std::make_unique<LineageAuthority>(o.security.pki_dir.empty()
                                                    ? LineageAuthority()
                                                    : LineageAuthority(o.security.pki_dir, o.security.name));
    requests = bus->Subscribe(topics::kApprovalRequest, [&](const groundcell::ApprovalRequest& r, const SampleInfo&) {
      std::lock_guard<std::mutex> lock(mu);
      if (book.OnRequest(r, WallNowNs())) changed.notify_all();
    });
    audits = bus->Subscribe(topics::kApprovalAudit, [&](const groundcell::ApprovalAudit& a, const SampleInfo&) {
      std::lock_guard<std::mutex> lock(mu);
      book.OnAudit(a);
      changed.notify_all();
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "groundcell console: cannot join DDS domain %d: %s\n", o.domain, e.what());
    return 1;
  }

  svr.set_default_headers({{"X-Frame-Options", "DENY"},
                           {"X-Content-Type-Options", "nosniff"},
                           {"Referrer-Policy", "no-referrer"},
                           {"Cache-Control", "no-store"},
                           {"Content-Security-Policy", "default-src 'self'; img-src 'self'; frame-ancestors 'none'"}});

  for (int i = 0; i < kWebAssetCount; ++i) {
    const WebAsset a = kWebAssets[i];
    svr.Get(a.path, [a](const httplib::Request&, httplib::Response& res) {
      res.set_content(a.body, std::string(a.content_type) + "; charset=utf-8");
    });
  }
  const WebAsset* index = nullptr;
  for (int i = 0; i < kWebAssetCount; ++i) {
    if (std::string(kWebAssets[i].path) == "/index.html") index = &kWebAssets[i];
  }
  auto page = [index](const httplib::Request&, httplib::Response& res) {
    res.set_content(index->body, std::string(index->content_type) + "; charset=utf-8");
  };
  svr.Get("/", page);
  svr.Get("/audit", page);
  svr.Get(R"(/request/(\d+))", page);

  // signed in: the session's approver, or a 401
  auto signed_in = [&](const httplib::Request& req, httplib::Response& res) -> std::optional<std::string> {
    std::lock_guard<std::mutex> lock(mu);
    auto who = book.Approver(SessionOf(req), WallNowNs());
    if (!who) Refuse(res, Refusal::kNotSignedIn, "sign in first");
    return who;
  };

  svr.Post("/api/signin", [&](const httplib::Request& req, httplib::Response& res) {
    const auto body = Body(req, res);
    if (!body) return;
    std::optional<std::string> session;
    {
      std::lock_guard<std::mutex> lock(mu);
      session = book.SignIn(Str(*body, "name"), Str(*body, "token"), WallNowNs());
    }
    if (!session) {
      std::fprintf(stderr, "groundcell console: refused a sign-in as '%s' from %s\n",
                   Str(*body, "name").substr(0, 32).c_str(), req.remote_addr.c_str());
      Json(res, 401, {{"refused", "bad_token"}, {"detail", "that name and token do not match the cell's token file"}});
      return;
    }
    res.set_header("Set-Cookie", std::string(kCookie) + "=" + *session + "; Path=/; HttpOnly; SameSite=Strict");
    Json(res, 200, {{"approver", Str(*body, "name")}, {"console", name}});
  });
  svr.Post("/api/signout", [&](const httplib::Request& req, httplib::Response& res) {
    {
      std::lock_guard<std::mutex> lock(mu);
      book.SignOut(SessionOf(req));
    }
    res.set_header("Set-Cookie", std::string(kCookie) + "=; Path=/; HttpOnly; SameSite=Strict; Max-Age=0");
    Json(res, 200, {{"signed_out", true}});
  });
  svr.Get("/api/me", [&](const httplib::Request& req, httplib::Response& res) {
    const auto who = signed_in(req, res);
    if (who) Json(res, 200, {{"approver", *who}, {"console", name}, {"deny_reasons", DenyReasons()}});
  });
  svr.Get("/api/audit", [&](const httplib::Request& req, httplib::Response& res) {
    if (!signed_in(req, res)) return;
    std::lock_guard<std::mutex> lock(mu);
    Json(res, 200, {{"audit", book.Audit()}, {"now_ms", WallNowNs() / 1'000'000}});
  });
  svr.Get(R"(/api/requests/(\d+))", [&](const httplib::Request& req, httplib::Response& res) {
    if (!signed_in(req, res)) return;
    const auto id = IdOf(req.matches[1]);
    std::lock_guard<std::mutex> lock(mu);
    nlohmann::json j = id ? book.Request(*id, WallNowNs()) : nlohmann::json();
    if (j.is_null()) return Refuse(res, Refusal::kUnknownRequest, "no such request");
    j["now_ms"] = WallNowNs() / 1'000'000;
    Json(res, 200, j);
  });
  svr.Get(R"(/api/requests/(\d+)/picture)", [&](const httplib::Request& req, httplib::Response& res) {
    if (!signed_in(req, res)) return;
    const auto id = IdOf(req.matches[1]);
    std::string rel, sha;
    {
      std::lock_guard<std::mutex> lock(mu);
      if (id) rel = book.PicturePath(*id), sha = book.PictureSha256(*id);
    }
    if (rel.empty()) return Refuse(res, Refusal::kUnknownRequest, "the request names no picture");
    std::ifstream in(o.run_dir + "/" + rel, std::ios::binary);
    if (!in) {
      return Json(res, 404, {{"refused", "no_picture"}, {"detail", rel + " is not in this host's run directory"}});
    }
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();
    if (Sha256Hex(bytes) != sha) {  // never show a picture other than the one the request was hashed with
      return Json(res, 409, {{"refused", "picture_changed"}, {"detail", rel + " is not the picture the request names"}});
    }
    res.set_content(bytes, "image/png");
  });

  // the decisions: publish the record, then say so to every open queue
  auto publish = [&](const WebConsoleBook::Outcome& out, Decision d, const std::string& shown, const std::string& why) {
    groundcell::ApprovalDecision rec = MakeDecision(*out.request, name, out.approver, d, shown, why, WallNowNs());
    signer->SignAsPublisher(rec);  // as console-web, which signed the approver in (docs/security.md)
    decisions.Write(rec);
    std::fprintf(stderr, "groundcell console: %s %s request %llu (hash %s) as %s\n",
                 d == DECISION_APPROVE ? "approved" : "denied", why.empty() ? "" : ("(" + why + ")").c_str(),
                 static_cast<unsigned long long>(out.request->id()), shown.substr(0, 12).c_str(), out.approver.c_str());
    book.Decided(out.request->id(), rec.id(), out.approver, d, WallNowNs());
    changed.notify_all();
    return rec;
  };
  svr.Post(R"(/api/requests/(\d+)/review)", [&](const httplib::Request& req, httplib::Response& res) {
    const auto body = Body(req, res);
    if (!body) return;
    const auto id = IdOf(req.matches[1]);
    std::lock_guard<std::mutex> lock(mu);
    const auto out = book.Review(SessionOf(req), id.value_or(0), Str(*body, "sha256"), WallNowNs());
    if (out.refusal != Refusal::kNone) return Refuse(res, out.refusal, out.detail);
    Json(res, 200, {{"review", out.review}, {"approver", out.approver}});
  });
  svr.Post(R"(/api/requests/(\d+)/approve)", [&](const httplib::Request& req, httplib::Response& res) {
    const auto body = Body(req, res);
    if (!body) return;
    const auto id = IdOf(req.matches[1]);
    std::lock_guard<std::mutex> lock(mu);
    const std::string shown = Str(*body, "sha256");
    const auto out =
        book.Approve(SessionOf(req), id.value_or(0), shown, Str(*body, "review"), Str(*body, "confirm"), WallNowNs());
    if (out.refusal != Refusal::kNone) return Refuse(res, out.refusal, out.detail);
    const auto rec = publish(out, DECISION_APPROVE, shown, "");
    Json(res, 200, {{"decision_id", std::to_string(rec.id())}, {"approver", out.approver}});
  });
  svr.Post(R"(/api/requests/(\d+)/deny)", [&](const httplib::Request& req, httplib::Response& res) {
    const auto body = Body(req, res);
    if (!body) return;
    const auto id = IdOf(req.matches[1]);
    std::lock_guard<std::mutex> lock(mu);
    const std::string shown = Str(*body, "sha256");
    const std::string reason = Str(*body, "reason");
    const auto out = book.Deny(SessionOf(req), id.value_or(0), shown, reason, WallNowNs());
    if (out.refusal != Refusal::kNone) return Refuse(res, out.refusal, out.detail);
    const auto rec = publish(out, DECISION_DENY, shown, reason);
    Json(res, 200, {{"decision_id", std::to_string(rec.id())}, {"approver", out.approver}});
  });

  // the live queue: one event at every change, a comment every 15 s to keep proxies from closing it
  svr.Get("/api/events", [&](const httplib::Request& req, httplib::Response& res) {
    if (!signed_in(req, res)) return;
    const std::string session = SessionOf(req);
    auto sent = std::make_shared<uint64_t>(UINT64_MAX);
    res.set_header("X-Accel-Buffering", "no");
    res.set_chunked_content_provider("text/event-stream", [&, sent, session](size_t, httplib::DataSink& sink) {
      std::unique_lock<std::mutex> lock(mu);
      changed.wait_for(lock, std::chrono::seconds(15), [&] { return g_stop || book.version() != *sent; });
      if (g_stop || !book.Approver(session, WallNowNs())) return false;  // signed out: the stream ends
      std::string event;
      if (book.version() != *sent) {
        *sent = book.version();
        const nlohmann::json j{{"version", *sent}, {"now_ms", WallNowNs() / 1'000'000}, {"queue", book.Queue(WallNowNs())}};
        event = "event: queue\ndata: " + j.dump() + "\n\n";
      } else {
        event = ": keep-alive\n\n";
      }
      lock.unlock();
      return sink.write(event.data(), event.size());
    });
  });

  g_stop = false;
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::thread stopper([&] {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.run_for_s);
    while (!g_stop && (o.run_for_s <= 0 || std::chrono::steady_clock::now() < end)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    g_stop = true;
    changed.notify_all();
    svr.stop();
  });
  std::printf("groundcell console: http://%s:%d/ (console %s, domain %d, %s)\n", o.bind.c_str(), port, name.c_str(),
              o.domain, o.token_file.c_str());
  std::fflush(stdout);
  if (o.bind != "127.0.0.1" && o.bind != "localhost" && o.bind != "::1") {
    std::fprintf(stderr,
                 "groundcell console: warning: listening on %s without TLS; tokens and decisions cross the network "
                 "in the clear\n",
                 o.bind.c_str());
  }
  const bool ok = svr.listen_after_bind();
  g_stop = true;
  changed.notify_all();
  stopper.join();
  requests = {};
  audits = {};
  decisions = {};
  bus.reset();
  return ok || g_stop ? 0 : 1;
}

}  // namespace groundcell::console
