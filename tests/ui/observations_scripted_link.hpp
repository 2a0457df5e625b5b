#pragma once
// A machine link that answers from a script (no machine): the snapshot and the queue's
// entries the test sets, every command recorded and answered by the test's function (accepted
// by default). For the observations page's fast tests.
#include <functional>
#include <future>
#include <mutex>
#include <vector>

#include "core/service/MachineLink.hpp"
#include "tests/core/ObservationFixtures.hpp"

namespace m3::ui::test {

using service::Command;
using service::CommandReply;

class ScriptedLink final : public service::MachineLink {
  public:
    ScriptedLink() : sky_(m3::test::shippedFiftyMetreModel()) {}
    std::future<CommandReply> submit(Command command) override {
        std::promise<CommandReply> p;
        CommandReply r;
        {
            std::lock_guard lock(mutex_);
            commands_.push_back(command);
            r = reply_ ? reply_(command) : CommandReply{true, "", 0, SupervisorState::Homed, 0.0};
        }
        p.set_value(r);
        return p.get_future();
    }
    void eStop() noexcept override {}
    bool latest(service::ServiceSnapshot& out) override {
        std::lock_guard lock(mutex_);
        if (snapshot_.sequence == 0) return false;
        out = snapshot_;
        return true;
    }
    std::size_t drainSeriesInto(const std::function<void(const service::SeriesSample&)>&) override {
        return 0;
    }
    bool simulated() const override { return true; }
    std::vector<Vec3> plannedFeedPath(std::uint64_t& version) const override {
        version = 0;
        return {};
    }
    std::vector<obs::QueueEntry> queueEntries() override {
        std::lock_guard lock(mutex_);
        return entries_;
    }
    const Config& config() const override { return m3::test::shippedFiftyMetreModel(); }
    const sky::SkyModel& sky() const override { return sky_; }

    void set(const service::ServiceSnapshot& s, const std::vector<obs::QueueEntry>& entries) {
        std::lock_guard lock(mutex_);
        const std::uint64_t next = snapshot_.sequence + 1;
        snapshot_ = s;
        snapshot_.sequence = next;
        entries_ = entries;
    }
    void replyWith(std::function<CommandReply(const Command&)> f) {
        std::lock_guard lock(mutex_);
        reply_ = std::move(f);
    }
    std::vector<Command> commands() {
        std::lock_guard lock(mutex_);
        return commands_;
    }
    void clearCommands() {
        std::lock_guard lock(mutex_);
        commands_.clear();
    }

  private:
    sky::SkyModel sky_;
    std::mutex mutex_;
    service::ServiceSnapshot snapshot_{};
    std::vector<obs::QueueEntry> entries_;
    std::vector<Command> commands_;
    std::function<CommandReply(const Command&)> reply_;
};

}  // namespace m3::ui::test
