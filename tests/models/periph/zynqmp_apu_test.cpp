// ZynqMP APU control registers against UG1087 (module APU): reset values, the
// IEN/IDS mask pair, the 64-bit RVBAR store of the standalone BSP's boot.S, and
// offsets without a register reading 0 with OKAY.
#include "models/periph/zynqmp_apu.h"

#include <gtest/gtest.h>

#include <functional>

#include "stereovp/regs/zynqmp_apu.h"
#include "tests/support/register_driver.h"
#include "tests/support/sc_bench.h"

namespace stereovp {
namespace {

namespace apu = regs::zynqmp_apu;

using Driver = test::RegisterDriver;

// A 64-bit write (RVBAR as one access).
void wr64(test::RegisterDriver& drv, uint64_t a, uint64_t v) {
    tlm::tlm_generic_payload t;
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    t.set_command(tlm::TLM_WRITE_COMMAND);
    t.set_address(a);
    t.set_data_ptr(reinterpret_cast<unsigned char*>(&v));
    t.set_data_length(8);
    t.set_streaming_width(8);
    drv.socket->b_transport(t, delay);
    EXPECT_EQ(t.get_response_status(), tlm::TLM_OK_RESPONSE);
}

TEST(ZynqmpApu, ResetValuesMaskAndRvbar) {
    ZynqmpApu a("apu");
    Driver drv("drv", a, [](Driver& drv) {
        EXPECT_EQ(drv.rd(apu::RVBARADDR0L::offset), 0xFFFF0000u) << "UG1087 reset value";
        EXPECT_EQ(drv.rd(apu::RVBARADDR0H::offset), 0u);
        EXPECT_EQ(drv.rd(apu::CONFIG_0::offset), 0xF0Fu);
        EXPECT_EQ(drv.rd(apu::PWRCTL::offset), 0u) << "cold reset: no power-down request";
        EXPECT_EQ(drv.rd(apu::IMR::offset), 1u) << "masked at reset";
        drv.wr(apu::IEN::offset, 1);
        EXPECT_EQ(drv.rd(apu::IMR::offset), 0u) << "IEN unmasks";
        drv.wr(apu::IDS::offset, 1);
        EXPECT_EQ(drv.rd(apu::IMR::offset), 1u) << "IDS masks";
        // boot.S: one 64-bit store of the vector base into RVBARADDR0L/H; bits [1:0] of L are reserved.
        wr64(drv, apu::RVBARADDR0L::offset, 0x0000008012345677ull);
        EXPECT_EQ(drv.rd(apu::RVBARADDR0L::offset), 0x12345674u);
        EXPECT_EQ(drv.rd(apu::RVBARADDR0H::offset), 0x80u);
        drv.wr(0x94, 0xFFFFFFFF);  // PWRSTAT, not modelled: RAZ/WI
        EXPECT_EQ(drv.rd(0x94), 0u);
    });
    test::run_bench();
}

}  // namespace
}  // namespace stereovp
