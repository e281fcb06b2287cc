#include "models/debug/gdb_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace stereovp {

namespace {
constexpr std::size_t kMaxPacket = 0x4000;

std::string hex_byte(unsigned v) {
    const uint8_t b = static_cast<uint8_t>(v);
    return rsp::to_hex(&b, 1);
}

// "addr,len" with optional ":data" after; false on a malformed request.
bool parse_range(const std::string& s, uint64_t& address, uint64_t& length, std::string* data = nullptr) {
    const auto comma = s.find(',');
    if (comma == std::string::npos) return false;
    const auto colon = s.find(':', comma);
    const auto a = rsp::parse_hex(std::string_view(s).substr(0, comma));
    const auto n = rsp::parse_hex(std::string_view(s).substr(comma + 1, colon == std::string::npos ? std::string::npos
                                                                                                   : colon - comma - 1));
    if (!a || !n) return false;
    address = *a;
    length = *n;
    if (data) {
        if (colon == std::string::npos) return false;
        *data = s.substr(colon + 1);
    }
    return true;
}
}  // namespace

GdbServer::GdbServer(unsigned port) {
    listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (listener_ < 0) throw std::runtime_error(std::string("gdb server: socket: ") + std::strerror(errno));
    const int one = 1;
    ::setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = htons(static_cast<uint16_t>(port));
    if (::bind(listener_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0 || ::listen(listener_, 1) < 0) {
        const std::string why = std::strerror(errno);
        ::close(listener_);
        throw std::runtime_error("--gdb " + std::to_string(port) + ": cannot listen on 127.0.0.1:" +
                                 std::to_string(port) + ": " + why);
    }
    socklen_t len = sizeof addr;
    ::getsockname(listener_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
}

GdbServer::~GdbServer() {
    close_client();
    if (listener_ >= 0) ::close(listener_);
}

void GdbServer::accept_connection() {
    do {
        client_ = ::accept(listener_, nullptr, nullptr);
    } while (client_ < 0 && errno == EINTR);
    if (client_ < 0) throw std::runtime_error(std::string("gdb server: accept: ") + std::strerror(errno));
    const int one = 1;
    ::setsockopt(client_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    ack_ = true;
    resumed_ = false;
}

bool GdbServer::poll_accept() {
    pollfd p{listener_, POLLIN, 0};
    if (::poll(&p, 1, 0) <= 0 || !(p.revents & POLLIN)) return false;
    accept_connection();
    return true;
}

void GdbServer::close_client() {
    if (client_ >= 0) ::close(client_);
    client_ = -1;
}

void GdbServer::send(const std::string& payload) {
    if (client_ < 0) return;
    const std::string f = rsp::frame(payload);
    for (std::size_t off = 0; off < f.size();) {
        const ssize_t n = ::send(client_, f.data() + off, f.size() - off, MSG_NOSIGNAL);
        if (n <= 0) {
            if (n < 0 && errno == EINTR) continue;
            close_client();
            return;
        }
        off += static_cast<std::size_t>(n);
    }
}

bool GdbServer::read_packet(std::string& packet) {
    char buf[512];
    while (client_ >= 0) {
        if (pending_pos_ == pending_.size()) {
            const ssize_t n = ::recv(client_, buf, sizeof buf, 0);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                close_client();
                return false;
            }
            pending_.assign(buf, static_cast<std::size_t>(n));
            pending_pos_ = 0;
        }
        while (pending_pos_ < pending_.size()) {
            switch (decoder_.feed(pending_[pending_pos_++])) {
            case rsp::Decoder::Event::packet:
                if (ack_) ::send(client_, "+", 1, MSG_NOSIGNAL);
                packet = decoder_.packet();
                return true;
            case rsp::Decoder::Event::bad_checksum:
                if (ack_) ::send(client_, "-", 1, MSG_NOSIGNAL);
                break;
            case rsp::Decoder::Event::interrupt:  // stopped already: nothing to interrupt
            case rsp::Decoder::Event::none:
                break;
            }
        }
    }
    return false;
}

bool GdbServer::interrupt_requested() {
    if (client_ < 0) return false;
    pollfd p{client_, POLLIN, 0};
    while (::poll(&p, 1, 0) > 0 && (p.revents & POLLIN)) {
        char buf[64];
        const ssize_t n = ::recv(client_, buf, sizeof buf, 0);
        if (n <= 0) {
            close_client();
            return false;
        }
        for (ssize_t i = 0; i < n; ++i)
            if (decoder_.feed(buf[i]) == rsp::Decoder::Event::interrupt) return true;
    }
    return false;
}

std::string GdbServer::stop_reply(const StopReason& why) const {
    std::string r = "T" + hex_byte(static_cast<unsigned>(why.signal));
    if (!why.watch.empty()) {
        char a[24];
        std::snprintf(a, sizeof a, "%llx", static_cast<unsigned long long>(why.watch_address));
        r += why.watch + ":" + a + ";";
    } else if (why.breakpoint) {
        r += "swbreak:;";
    }
    return r + "thread:1;";
}

std::string GdbServer::read_registers(GdbTarget& t) {
    std::string out;
    std::vector<uint8_t> bytes;
    for (int i = 0; i < t.general_register_count(); ++i) {
        if (!t.read_register(i, bytes)) return "E01";
        out += rsp::to_hex(bytes.data(), bytes.size());
    }
    return out;
}

std::string GdbServer::memory(GdbTarget& t, const std::string& p) {
    uint64_t address, length;
    std::string data;
    if (p[0] == 'm') {
        if (!parse_range(p.substr(1), address, length) || length > kMaxPacket / 2) return "E01";
        std::vector<uint8_t> bytes(length);
        if (!t.read_memory(address, bytes.data(), bytes.size())) return "E14";  // EFAULT
        return rsp::to_hex(bytes.data(), bytes.size());
    }
    if (!parse_range(p.substr(1), address, length, &data)) return "E01";
    std::vector<uint8_t> bytes;
    if (p[0] == 'M') {
        auto decoded = rsp::from_hex(data);
        if (!decoded) return "E01";
        bytes = std::move(*decoded);
    } else {
        bytes.assign(data.begin(), data.end());  // X: binary, already unescaped
    }
    if (bytes.size() != length) return "E01";
    return t.write_memory(address, bytes.data(), bytes.size()) ? "OK" : "E14";
}

std::string GdbServer::breakpoint(GdbTarget& t, const std::string& p) {
    const bool insert = p[0] == 'Z';
    const int type = p.size() > 1 ? p[1] - '0' : -1;
    uint64_t address, kind;
    if (p.size() < 3 || p[2] != ',' || !parse_range(p.substr(3), address, kind)) return "E01";
    if (type == 0 || type == 1) return t.set_breakpoint(address, insert) ? "OK" : "E01";
    if (type >= 2 && type <= 4)
        return t.set_watchpoint(static_cast<GdbTarget::Watch>(type), address, kind, insert) ? "OK" : "E01";
    return "";
}

std::string GdbServer::handle_query(GdbTarget& t, const std::string& p) {
    if (p.rfind("qSupported", 0) == 0)
        return "PacketSize=" + std::to_string(kMaxPacket) +
               ";qXfer:features:read+;swbreak+;hwbreak+;QStartNoAckMode+;vContSupported+";
    if (p == "qAttached") return "1";
    if (p == "qC") return "QC1";
    if (p == "qfThreadInfo") return "m1";
    if (p == "qsThreadInfo") return "l";
    if (p.rfind("qSymbol", 0) == 0) return "OK";
    if (p.rfind("qRcmd,", 0) == 0) {
        const auto cmd = rsp::from_hex(std::string_view(p).substr(6));
        if (!cmd) return "E01";
        std::string text = t.monitor(std::string(cmd->begin(), cmd->end()));
        if (text.empty()) text = "unknown monitor command; try 'monitor help'\n";
        for (std::size_t off = 0; off < text.size(); off += 512) send("O" + rsp::to_hex(std::string_view(text).substr(off, 512)));
        return "OK";
    }
    const std::string xfer = "qXfer:features:read:target.xml:";
    if (p.rfind(xfer, 0) == 0) {
        uint64_t offset, length;
        if (!parse_range(p.substr(xfer.size()), offset, length)) return "E01";
        const std::string xml = t.target_xml();
        if (offset >= xml.size()) return "l";
        const std::string chunk = xml.substr(offset, std::min<uint64_t>(length, kMaxPacket - 1));
        return (offset + chunk.size() >= xml.size() ? "l" : "m") + chunk;
    }
    return "";
}

GdbServer::Resume GdbServer::stopped(GdbTarget& t, const StopReason& why) {
    last_ = why;
    if (resumed_) send(stop_reply(why));
    resumed_ = false;
    std::string p;
    while (read_packet(p)) {
        if (p.empty()) {
            send("");
            continue;
        }
        std::string reply;
        std::vector<uint8_t> bytes;
        switch (p[0]) {
        case '?': reply = stop_reply(last_); break;
        case 'g': reply = read_registers(t); break;
        case 'G': {
            auto all = rsp::from_hex(std::string_view(p).substr(1));
            reply = all ? "OK" : "E01";
            std::size_t off = 0;
            for (int i = 0; all && i < t.general_register_count(); ++i) {
                if (!t.read_register(i, bytes) || off + bytes.size() > all->size()) break;
                t.write_register(i, std::vector<uint8_t>(all->begin() + off, all->begin() + off + bytes.size()));
                off += bytes.size();
            }
            break;
        }
        case 'p': {
            const auto n = rsp::parse_hex(std::string_view(p).substr(1));
            reply = n && t.read_register(static_cast<int>(*n), bytes) ? rsp::to_hex(bytes.data(), bytes.size()) : "E01";
            break;
        }
        case 'P': {
            const auto eq = p.find('=');
            const auto n = rsp::parse_hex(std::string_view(p).substr(1, eq - 1));
            const auto v = eq == std::string::npos ? std::nullopt : rsp::from_hex(std::string_view(p).substr(eq + 1));
            reply = n && v && t.write_register(static_cast<int>(*n), *v) ? "OK" : "E01";
            break;
        }
        case 'm':
        case 'M':
        case 'X': reply = memory(t, p); break;
        case 'Z':
        case 'z': reply = breakpoint(t, p); break;
        case 'c':
        case 'C': resumed_ = true; return Resume::cont;
        case 's':
        case 'S': resumed_ = true; return Resume::step;
        case 'D': send("OK"); close_client(); return Resume::detach;
        case 'k': close_client(); return Resume::kill;
        case 'H':
        case 'T': reply = "OK"; break;
        case 'q': reply = handle_query(t, p); break;
        case 'Q':
            if (p == "QStartNoAckMode") {
                send("OK");
                ack_ = false;
                continue;
            }
            break;
        case 'v':
            if (p == "vCont?") {
                reply = "vCont;c;C;s;S";
            } else if (p.rfind("vCont;", 0) == 0) {
                resumed_ = true;
                return p[6] == 's' || p[6] == 'S' ? Resume::step : Resume::cont;
            } else if (p.rfind("vKill", 0) == 0) {
                send("OK");
                close_client();
                return Resume::kill;
            }
            break;
        default: break;
        }
        send(reply);
    }
    return Resume::detach;  // GDB went away: run on without it
}

void GdbServer::exited(int status) {
    send("W" + hex_byte(static_cast<unsigned>(status)));
    close_client();
}

void GdbServer::terminated(int signal) {
    send("X" + hex_byte(static_cast<unsigned>(signal)));
    close_client();
}

}  // namespace stereovp
