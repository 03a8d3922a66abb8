// Device interrupts per CPU from /proc/interrupts, and the quiet CPU chosen from them, on the
// text of real machines: this 2-vCPU Firecracker guest (x86, virtio) and a Raspberry Pi 4
// style ARM64 board (GIC, per-CPU timer lines, IPI lines) as the kernel prints them.
#include <CppUTest/TestHarness.h>

#include <string>

#include "firmware_like/interrupt_load.hpp"

using ace::rt::CpuInterrupts;
using ace::rt::device_interrupts_per_cpu;
using ace::rt::quietest_cpu;

namespace {

// Columns as the kernel aligns them; the counts summed by hand below each text.
const char* kVirtioGuest =
    "           CPU0       CPU1       \n"
    " 24:          1          0  IO-APIC   5-edge      ACPI:Ged\n"
    " 26:          0          2  IO-APIC   4-edge      ttyS0\n"
    " 32:       1807          0 PCI-MSIX-0000:00:01.0   4-edge      virtio0-reporting_vq\n"
    " 36:          0     699788 PCI-MSIX-0000:00:02.0   1-edge      virtio1-req.0\n"
    " 39:      28253          0 PCI-MSIX-0000:00:03.0   2-edge      virtio2-output.0\n"
    " 42:          0      22302 PCI-MSIX-0000:00:04.0   2-edge      virtio3-tx\n"
    "NMI:          0          0   Non-maskable interrupts\n"
    "LOC:   13267004   14030793   Local timer interrupts\n"
    "RES:    8674081    8557648   Rescheduling interrupts\n"
    "CAL:   15242433   12968767   Function call interrupts\n"
    "ERR:          0\n"
    "MIS:          0\n";
// CPU0: 1 + 1807 + 28253 = 30061; CPU1: 2 + 699788 + 22302 = 722092.

const char* kArmBoard =
    "           CPU0       CPU1       CPU2       CPU3       \n"
    " 11:    5120413    4980112    5003317    5101200     GICv2  30 Level     arch_timer\n"
    " 21:          0          0          0          0     GICv2 150 Level     fe980000.usb\n"
    " 35:      80412          0          0          0     GICv2  65 Level     fe00b880.mailbox\n"
    " 40:     912004          0          0          0     GICv2 189 Level     eth0\n"
    "IPI0:     20311      18007      17520      18890       Rescheduling interrupts\n"
    "IPI1:      4410       5120       4981       5002       Function call interrupts\n"
    "Err:          0\n";
// arch_timer alike on every CPU; CPU0 also takes eth0 and the mailbox.

}  // namespace

TEST_GROUP(InterruptLoad){};

TEST(InterruptLoad, CountsTheNumberedLinesOfEachCpu) {
  const auto per_cpu = device_interrupts_per_cpu(kVirtioGuest);
  CHECK_EQUAL(2u, per_cpu.size());
  CHECK_EQUAL(0, per_cpu[0].cpu);
  CHECK_EQUAL(30061u, per_cpu[0].count);
  CHECK_EQUAL(1, per_cpu[1].cpu);
  CHECK_EQUAL(722092u, per_cpu[1].count);
  // The disk's interrupts all go to CPU1: the control loop belongs on CPU0.
  CHECK_EQUAL(0, quietest_cpu(per_cpu));
}

TEST(InterruptLoad, APerCpuTimerDoesNotHideTheDevices) {
  const auto per_cpu = device_interrupts_per_cpu(kArmBoard);
  CHECK_EQUAL(4u, per_cpu.size());
  CHECK_EQUAL(5120413u + 80412u + 912004u, per_cpu[0].count);
  CHECK_EQUAL(4980112u, per_cpu[1].count);
  // CPU1's count is within three quarters of the busiest (CPU0): no clear choice.
  CHECK_EQUAL(-1, quietest_cpu(per_cpu));
}

TEST(InterruptLoad, OfflineCpusAreNeverChosen) {
  // CPU1 offline: its column is absent, and CPU2 is the quiet one.
  const char* text =
      "           CPU0       CPU2\n"
      " 36:     699788          3  PCI-MSIX virtio1-req.0\n";
  const auto per_cpu = device_interrupts_per_cpu(text);
  CHECK_EQUAL(2u, per_cpu.size());
  CHECK_EQUAL(2, per_cpu[1].cpu);
  CHECK_EQUAL(2, quietest_cpu(per_cpu));
}

TEST(InterruptLoad, MalformedOrEmptyTextGivesNoChoice) {
  CHECK_TRUE(device_interrupts_per_cpu("").empty());
  CHECK_TRUE(device_interrupts_per_cpu("garbage\n 1: 2 3\n").empty());
  CHECK_TRUE(device_interrupts_per_cpu(std::string(4096, '\xff')).empty());
  // A truncated line counts what it has.
  const auto partial = device_interrupts_per_cpu("  CPU0  CPU1\n 5:   7\n 6:  x 9\n");
  CHECK_EQUAL(7u, partial[0].count);
  CHECK_EQUAL(0u, partial[1].count);
  CHECK_EQUAL(-1, quietest_cpu({}));
  CHECK_EQUAL(-1, quietest_cpu({{0, 5}}));
  CHECK_EQUAL(-1, quietest_cpu({{0, 0}, {1, 0}}));
  // Counts near 2^64 do not overflow the comparison.
  CHECK_EQUAL(1, quietest_cpu({{0, ~0ull}, {1, 1ull << 62}}));
}

TEST(InterruptLoad, ThisMachinesTextParses) {
  const std::string text = ace::rt::read_proc_interrupts();
  CHECK_FALSE(text.empty());
  CHECK_FALSE(device_interrupts_per_cpu(text).empty());
}
