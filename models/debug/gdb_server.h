#pragma once
#include <cstdint>
#include <string>

#include "models/debug/gdb_target.h"
#include "models/debug/rsp_packet.h"

namespace stereovp {

/// @brief GDB remote serial protocol server on a TCP port (--gdb PORT).
///
/// The core calls stopped() whenever it stops for the debugger (at entry
/// with --gdb-wait, breakpoint, watchpoint, end of a step, Ctrl-C); it
/// answers packets until GDB resumes, steps, detaches or kills, and returns
/// that. While it runs the core calls interrupt_requested() now and then.
class GdbServer {
public:
    enum class Resume { cont, step, detach, kill };
    struct StopReason {
        explicit StopReason(int sig = 5) : signal(sig) {}
        int signal;                ///< SIGTRAP (5); 2 for Ctrl-C, 11 for a fault
        std::string watch;         ///< "watch", "rwatch" or "awatch" with address, for a watchpoint
        uint64_t watch_address = 0;
        bool breakpoint = false;   ///< a Z0/Z1 breakpoint (reported as swbreak)
    };

    /// Listens on 127.0.0.1:`port` (0 = any free port); throws std::runtime_error.
    explicit GdbServer(unsigned port);
    ~GdbServer();
    GdbServer(const GdbServer&) = delete;
    GdbServer& operator=(const GdbServer&) = delete;

    unsigned port() const { return port_; }
    /// Blocks until GDB connects.
    void accept_connection();
    bool connected() const { return client_ >= 0; }
    /// Non-blocking: accepts a connection if GDB is trying to attach.
    bool poll_accept();

    Resume stopped(GdbTarget& target, const StopReason& why);
    /// The firmware exited (W) or the run ended on a fault (X); closes the connection.
    void exited(int status);
    void terminated(int signal);
    /// Non-blocking: has GDB sent Ctrl-C?
    bool interrupt_requested();

private:
    bool read_packet(std::string& packet);  // false: connection closed
    void send(const std::string& payload);
    std::string stop_reply(const StopReason& why) const;
    std::string handle_query(GdbTarget& t, const std::string& p);
    std::string read_registers(GdbTarget& t);
    std::string memory(GdbTarget& t, const std::string& p);
    std::string breakpoint(GdbTarget& t, const std::string& p);
    void close_client();

    int listener_ = -1;
    int client_ = -1;
    unsigned port_ = 0;
    rsp::Decoder decoder_;
    std::string pending_;  // bytes received but not yet decoded
    std::size_t pending_pos_ = 0;
    bool ack_ = true;       // until QStartNoAckMode
    bool resumed_ = false;  // GDB waits for a stop reply
    StopReason last_;
};

}  // namespace stereovp
