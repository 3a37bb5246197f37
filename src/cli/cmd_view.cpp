// coverbal view OUTDIR [--port N]: serves a render's folder (index.html, animation.glb, speech.wav,
// timeline.json) on 127.0.0.1 so a browser can open the viewer, and prints the address. A small static
// HTTP/1.1 server: GET and HEAD, byte ranges (the audio element seeks with them), files inside OUTDIR only.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <thread>

#include "cli/command.h"

namespace coverbal::cli {
namespace {

namespace fs = std::filesystem;

std::string outdir_arg;
int port_arg = 8000;
double for_seconds = 0.0;

std::string content_type(const fs::path& p) {
  const std::string e = p.extension().string();
  if (e == ".html") return "text/html; charset=utf-8";
  if (e == ".js") return "text/javascript; charset=utf-8";
  if (e == ".json") return "application/json";
  if (e == ".glb") return "model/gltf-binary";
  if (e == ".wav") return "audio/wav";
  if (e == ".svg") return "image/svg+xml";
  if (e == ".png") return "image/png";
  if (e == ".css") return "text/css";
  if (e == ".bvh" || e == ".txt") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

bool send_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t k = ::send(fd, data, n, MSG_NOSIGNAL);
    if (k <= 0) {
      if (k < 0 && errno == EINTR) continue;
      return false;
    }
    data += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

void respond(int fd, int status, const char* reason, const std::string& body) {
  const std::string head =
      "HTTP/1.1 " + std::to_string(status) + " " + reason +
      "\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: " + std::to_string(body.size()) +
      "\r\nConnection: close\r\n\r\n";
  send_all(fd, head.data(), head.size()) && send_all(fd, body.data(), body.size());
}

// The path of a request target inside root, or nullopt for anything that could leave it.
std::optional<fs::path> resolve(const fs::path& root, std::string target) {
  target = target.substr(0, target.find_first_of("?#"));
  std::string decoded;
  for (std::size_t i = 0; i < target.size(); ++i) {
    if (target[i] == '%' && i + 2 < target.size() &&
        std::isxdigit(static_cast<unsigned char>(target[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(target[i + 2]))) {
      decoded += static_cast<char>(std::stoi(target.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      decoded += target[i];
    }
  }
  if (decoded.empty() || decoded[0] != '/' || decoded.find('\0') != std::string::npos ||
      decoded.find('\\') != std::string::npos) {
    return std::nullopt;
  }
  if (decoded.back() == '/') decoded += "index.html";
  fs::path rel;
  for (const auto& part : fs::path(decoded.substr(1))) {
    if (part == ".." || part == ".") return std::nullopt;
    rel /= part;
  }
  std::error_code ec;
  const fs::path full = fs::weakly_canonical(root / rel, ec);
  if (ec) return std::nullopt;
  const auto [r, f] = std::mismatch(root.begin(), root.end(), full.begin(), full.end());
  if (r != root.end()) return std::nullopt;  // a symbolic link out of the folder
  return full;
}

void serve(int fd, const fs::path& root) {
  timeval tv{5, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::string req;
  char buf[4096];
  while (req.find("\r\n\r\n") == std::string::npos) {
    const ssize_t k = ::recv(fd, buf, sizeof buf, 0);
    if (k <= 0) return;
    req.append(buf, static_cast<std::size_t>(k));
    if (req.size() > 16384) return respond(fd, 431, "Request Header Fields Too Large", "request too large\n");
  }
  const std::size_t sp1 = req.find(' '), sp2 = sp1 == std::string::npos ? sp1 : req.find(' ', sp1 + 1);
  if (sp2 == std::string::npos) return respond(fd, 400, "Bad Request", "bad request\n");
  const std::string method = req.substr(0, sp1), target = req.substr(sp1 + 1, sp2 - sp1 - 1);
  if (method != "GET" && method != "HEAD")
    return respond(fd, 405, "Method Not Allowed", "GET or HEAD only\n");
  const auto path = resolve(root, target);
  std::error_code ec;
  if (!path || !fs::is_regular_file(*path, ec)) return respond(fd, 404, "Not Found", "not found\n");
  const auto size = fs::file_size(*path, ec);
  if (ec) return respond(fd, 404, "Not Found", "not found\n");

  // One byte range, as browsers ask for media: bytes=a-b, bytes=a- or bytes=-n.
  std::uintmax_t first = 0, last = size == 0 ? 0 : size - 1;
  bool ranged = false;
  std::string lower = req;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::size_t rh = lower.find("\r\nrange: bytes=");
  if (rh != std::string::npos) {
    const std::string spec = req.substr(rh + 15, req.find("\r\n", rh + 2) - rh - 15);
    const std::size_t dash = spec.find('-');
    try {
      if (dash == std::string::npos || spec.find(',') != std::string::npos)
        throw std::invalid_argument("range");
      const std::string a = spec.substr(0, dash), b = spec.substr(dash + 1);
      if (a.empty()) {
        const std::uintmax_t n = std::stoull(b);
        first = n >= size ? 0 : size - n;
      } else {
        first = std::stoull(a);
        if (!b.empty()) last = std::min<std::uintmax_t>(std::stoull(b), last);
      }
      if (first > last || first >= size) throw std::out_of_range("range");
      ranged = true;
    } catch (const std::exception&) {
      const std::string head = "HTTP/1.1 416 Range Not Satisfiable\r\nContent-Range: bytes */" +
                               std::to_string(size) + "\r\nContent-Length: 0\r\nConnection: close\r\n\r\n";
      send_all(fd, head.data(), head.size());
      return;
    }
  }
  const std::uintmax_t length = size == 0 ? 0 : last - first + 1;
  std::string head = std::string("HTTP/1.1 ") + (ranged ? "206 Partial Content" : "200 OK") +
                     "\r\nContent-Type: " + content_type(*path) +
                     "\r\nContent-Length: " + std::to_string(length) +
                     "\r\nAccept-Ranges: bytes\r\nCache-Control: no-cache\r\nConnection: close\r\n";
  if (ranged)
    head += "Content-Range: bytes " + std::to_string(first) + "-" + std::to_string(last) + "/" +
            std::to_string(size) + "\r\n";
  head += "\r\n";
  if (!send_all(fd, head.data(), head.size()) || method == "HEAD") return;
  std::ifstream in(*path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(first));
  std::uintmax_t left = length;
  std::string chunk(1 << 16, '\0');
  while (left > 0 && in) {
    const auto n = static_cast<std::streamsize>(std::min<std::uintmax_t>(left, chunk.size()));
    in.read(chunk.data(), n);
    if (in.gcount() <= 0 || !send_all(fd, chunk.data(), static_cast<std::size_t>(in.gcount()))) return;
    left -= static_cast<std::uintmax_t>(in.gcount());
  }
}

int run_view() {
  std::error_code ec;
  if (!fs::is_directory(outdir_arg, ec)) {
    std::cerr << outdir_arg << ": error: not a folder\n";
    return kInvalidInput;
  }
  const fs::path root = fs::canonical(outdir_arg, ec);
  if (ec || !fs::is_regular_file(root / "index.html")) {
    std::cerr << outdir_arg << ": error: no index.html here (coverbal render writes it)\n";
    return kInvalidInput;
  }
  if (port_arg < 0 || port_arg > 65535) {
    std::cerr << "coverbal view: error: --port must be 0..65535\n";
    return kUsage;
  }
  std::signal(SIGPIPE, SIG_IGN);
  const int server = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (server < 0) {
    std::cerr << "coverbal view: error: socket: " << std::strerror(errno) << "\n";
    return kEnvironment;
  }
  const int one = 1;
  setsockopt(server, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port_arg));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(server, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(server, 64) != 0) {
    std::cerr << "coverbal view: error: cannot listen on 127.0.0.1:" << port_arg << ": "
              << std::strerror(errno) << "\n";
    ::close(server);
    return kEnvironment;
  }
  socklen_t len = sizeof addr;
  getsockname(server, reinterpret_cast<sockaddr*>(&addr), &len);
  std::cout << "coverbal view: serving " << root.string() << " at http://127.0.0.1:" << ntohs(addr.sin_port)
            << "/ (Ctrl-C stops)" << std::endl;

  static std::atomic<int> active{0};
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    int timeout_ms = -1;
    if (for_seconds > 0) {
      const double left =
          for_seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (left <= 0) break;
      timeout_ms = static_cast<int>(left * 1000) + 1;
    }
    pollfd p{server, POLLIN, 0};
    const int r = ::poll(&p, 1, timeout_ms);
    if (r < 0 && errno != EINTR) break;
    if (r <= 0) continue;
    const int client = ::accept4(server, nullptr, nullptr, SOCK_CLOEXEC);
    if (client < 0) continue;
    // A thread per connection (each closes after one response), at most 32 at once.
    if (active.load() >= 32) {
      serve(client, root);
      ::close(client);
      continue;
    }
    ++active;
    std::thread([client, root] {
      serve(client, root);
      ::close(client);
      --active;
    }).detach();
  }
  ::close(server);
  return kOk;
}

const Register reg{{
    .setup =
        [](CLI::App& app) {
          auto* sub =
              app.add_subcommand("view", "Serve a render's folder on 127.0.0.1 for the browser viewer");
          sub->add_option("OUTDIR", outdir_arg,
                          "The folder coverbal render wrote (index.html, animation.glb, ...)")
              ->required()
              ->check(non_empty());
          sub->add_option("--port", port_arg, "The port to listen on (0: any free one)")
              ->capture_default_str();
          sub->add_option("--for", for_seconds, "Stop after this many seconds (0: run until interrupted)")
              ->check(finite_range(0.0, std::numeric_limits<double>::infinity()));
          return sub;
        },
    .run = [] { return run_view(); },
    .order = 60,
}};

}  // namespace
}  // namespace coverbal::cli
