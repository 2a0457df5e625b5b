// The queue view against a scripted link (no machine): which buttons are on for which
// snapshot and selection, the held mark, the abort's confirm step, a refusal's reason, and
// the commands a drop sends. Fast and deterministic; the real machine is in
// observations_page_e2e_test.
#include <gtest/gtest.h>

#include <QApplication>
#include <QPushButton>
#include <QTest>

#include "tests/ui/observations_scripted_link.hpp"
#include "ui/observations/QueueView.hpp"

namespace m3::ui {
namespace {

using service::Command;
using service::CommandReply;
using service::QueueAction;

using test::ScriptedLink;

obs::QueueEntry entry(std::int64_t id, obs::State state, int position, const char* name) {
    obs::QueueEntry e;
    e.id = id;
    e.state = state;
    e.position = position;
    e.observation.id = id;
    e.observation.source.name = name;
    e.plannedStartUnixS = 1797555600.0 + static_cast<double>(id) * 60.0;
    if (state == obs::State::Completed) e.reason = "all segments observed";
    return e;
}

template <typename Pred>
bool waitUntil(double timeoutS, Pred pred) {
    for (int k = 0; k < static_cast<int>(timeoutS * 100.0); ++k) {
        if (pred()) return true;
        QTest::qWait(10);
    }
    return pred();
}

class QueueViewScripted : public ::testing::Test {
  protected:
    void SetUp() override {
        observing_.queueRunning = true;
        observing_.activeId = 1;
        observing_.activeState = obs::State::Observing;
        observing_.runnerPhase = obs::RunnerPhase::Moving;
        observing_.state = SupervisorState::Tracking;
        entries_ = {
            entry(1, obs::State::Observing, 1, "3C 286"), entry(2, obs::State::Queued, 2, "3C 48"),
            entry(3, obs::State::Queued, 3, "Cyg A"), entry(5, obs::State::Queued, 4, "M31"),
            entry(4, obs::State::Completed, 0, "Cas A")};
        link_.set(observing_, entries_);
        client_ = std::make_unique<MachineClient>(link_);
        client_->setPollIntervalMs(10);
        view_ = std::make_unique<QueueView>(*client_);
        view_->resize(900, 400);
        view_->show();
        ASSERT_TRUE(waitUntil(3.0, [&] {
            return view_->table()->rowCount() == 5 && client_->haveSnapshot() &&
                   button("queueStop")->isEnabled();
        }));
    }
    QPushButton* button(const char* name) {
        auto* b = view_->findChild<QPushButton*>(QString::fromLatin1(name));
        EXPECT_NE(b, nullptr) << name;
        return b;
    }
    std::vector<Command> queueCommands(QueueAction action) {
        std::vector<Command> out;
        for (const Command& c : link_.commands())
            if (c.kind == Command::Kind::Queue && c.queue == action) out.push_back(c);
        return out;
    }

    ScriptedLink link_;
    service::ServiceSnapshot observing_{};
    std::vector<obs::QueueEntry> entries_;
    std::unique_ptr<MachineClient> client_;
    std::unique_ptr<QueueView> view_;
};

TEST_F(QueueViewScripted, TheTableShowsEachEntryAndTheButtonsFollowTheSnapshotAndSelection) {
    QTableWidget* t = view_->table();
    EXPECT_EQ(view_->ids(), (std::vector<std::int64_t>{1, 2, 3, 5, 4}));
    EXPECT_EQ(t->item(0, QueueView::Position)->text(), QStringLiteral("1"));
    EXPECT_EQ(t->item(0, QueueView::Source)->text(), QStringLiteral("3C 286"));
    EXPECT_EQ(t->item(0, QueueView::Mode)->text(), QStringLiteral("track"));
    EXPECT_EQ(t->item(0, QueueView::PlannedStart)->text(), QStringLiteral("2026-12-18T01:01:00Z"));
    EXPECT_EQ(view_->stateText(1), QStringLiteral("Observing"));
    EXPECT_EQ(view_->stateText(2), QStringLiteral("Queued"));
    EXPECT_EQ(view_->stateText(4), QStringLiteral("Completed"));
    EXPECT_EQ(view_->reasonText(4), QStringLiteral("all segments observed"));
    EXPECT_EQ(t->item(4, QueueView::Position)->text(), QStringLiteral("–"));
    // Coloured by state.
    EXPECT_NE(t->item(0, QueueView::State)->background().color(),
              t->item(1, QueueView::State)->background().color());
    EXPECT_NE(t->item(4, QueueView::State)->background().color(),
              t->item(1, QueueView::State)->background().color());

    // Running, observing, tracking.
    EXPECT_FALSE(button("queueRun")->isEnabled());
    EXPECT_TRUE(button("queueStop")->isEnabled());
    EXPECT_TRUE(button("queueHold")->isEnabled());
    EXPECT_FALSE(button("queueResume")->isEnabled());
    EXPECT_TRUE(button("queueAbort")->isEnabled());
    // The selection: the first queued one cannot pass the active one, the last not the end;
    // the active one is not removed; history neither moves nor blocks a removal.
    const auto expectMoves = [&](std::int64_t id, bool up, bool down, bool remove) {
        view_->selectId(id);
        EXPECT_EQ(view_->selectedId(), id);
        EXPECT_EQ(button("queueMoveUp")->isEnabled(), up) << id;
        EXPECT_EQ(button("queueMoveDown")->isEnabled(), down) << id;
        EXPECT_EQ(button("queueRemove")->isEnabled(), remove) << id;
    };
    expectMoves(1, false, false, false);
    expectMoves(2, false, true, true);
    expectMoves(3, true, true, true);
    expectMoves(5, true, false, true);
    expectMoves(4, false, false, true);

    // Held: marked in the table with the supervisor's reason; hold off, resume on.
    service::ServiceSnapshot held = observing_;
    held.state = SupervisorState::Holding;
    held.stopReason.assign("holding: operator hold");
    link_.set(held, entries_);
    ASSERT_TRUE(
        waitUntil(2.0, [&] { return view_->stateText(1) == QStringLiteral("Observing (held)"); }));
    EXPECT_EQ(view_->reasonText(1), QStringLiteral("holding: operator hold"));
    EXPECT_FALSE(button("queueHold")->isEnabled());
    EXPECT_TRUE(button("queueResume")->isEnabled());

    // Idle and stopped: run on, the rest off.
    service::ServiceSnapshot idle{};
    idle.state = SupervisorState::Homed;
    std::vector<obs::QueueEntry> queued = {entry(2, obs::State::Queued, 1, "3C 48")};
    link_.set(idle, queued);
    client_->refreshQueue();
    ASSERT_TRUE(
        waitUntil(2.0, [&] { return button("queueRun")->isEnabled() && t->rowCount() == 1; }));
    EXPECT_FALSE(button("queueStop")->isEnabled());
    EXPECT_FALSE(button("queueHold")->isEnabled());
    EXPECT_FALSE(button("queueResume")->isEnabled());
    EXPECT_FALSE(button("queueAbort")->isEnabled());
    // Every control has its accessible name and a tooltip naming its shortcut.
    for (const char* name : {"queueRun", "queueStop", "queueHold", "queueResume", "queueAbort",
                             "queueMoveUp", "queueMoveDown", "queueRemove"}) {
        QPushButton* b = button(name);
        EXPECT_FALSE(b->accessibleName().isEmpty()) << name;
        EXPECT_FALSE(b->shortcut().isEmpty()) << name;
        EXPECT_TRUE(b->toolTip().contains(b->shortcut().toString(QKeySequence::NativeText)))
            << name;
    }
}

TEST_F(QueueViewScripted, AbortTakesASecondPressAndTheFirstOneLapses) {
    QTest::mouseClick(button("queueAbort"), Qt::LeftButton);
    EXPECT_TRUE(view_->abortArmed());
    QTest::qWait(300);
    EXPECT_TRUE(queueCommands(QueueAction::Abort).empty());  // nothing sent yet
    QTest::mouseClick(button("queueAbort"), Qt::LeftButton);
    EXPECT_FALSE(view_->abortArmed());
    ASSERT_TRUE(waitUntil(2.0, [&] { return queueCommands(QueueAction::Abort).size() == 1; }));
    EXPECT_EQ(queueCommands(QueueAction::Abort).front().reason, "aborted by the operator");

    // A single press lapses after 5 s: the next press arms again rather than aborting.
    link_.clearCommands();
    QTest::mouseClick(button("queueAbort"), Qt::LeftButton);
    ASSERT_TRUE(view_->abortArmed());
    ASSERT_TRUE(waitUntil(6.0, [&] { return !view_->abortArmed(); }));
    QTest::mouseClick(button("queueAbort"), Qt::LeftButton);
    EXPECT_TRUE(view_->abortArmed());
    QTest::qWait(300);
    EXPECT_TRUE(queueCommands(QueueAction::Abort).empty());
}

TEST_F(QueueViewScripted, ARefusedCommandShowsTheCoresReason) {
    link_.replyWith([](const Command& c) {
        CommandReply r;
        r.accepted = c.queue != QueueAction::MoveUp;
        if (!r.accepted) r.reason = "observation 2 is the first queued one; it cannot move up";
        return r;
    });
    view_->selectId(2);
    view_->moveSelectedUp();  // a stale click: the button is off, the slot still reached
    ASSERT_TRUE(
        waitUntil(2.0, [&] { return view_->statusText().contains(QStringLiteral("refused")); }));
    EXPECT_TRUE(view_->statusText().contains(
        QStringLiteral("observation 2 is the first queued one; it cannot move up")))
        << view_->statusText().toStdString();
    ASSERT_EQ(queueCommands(QueueAction::MoveUp).size(), 1u);
    EXPECT_EQ(queueCommands(QueueAction::MoveUp).front().id, 2);
    // An accepted one says so.
    QTest::mouseClick(button("queueHold"), Qt::LeftButton);
    ASSERT_TRUE(
        waitUntil(2.0, [&] { return view_->statusText().contains(QStringLiteral("Hold: done")); }));
}

TEST_F(QueueViewScripted, ADropSendsAsManyMovesAsItTakesAndOnlyForQueuedEntries) {
    QueueTable* t = view_->table();
    const auto drop = [&](std::int64_t from, std::int64_t onto) {
        view_->selectId(from);
        const QRect r = t->visualItemRect(t->item(view_->rowOf(onto), QueueView::Source));
        t->dropCurrentRowAt(r.center());
    };
    drop(5, 2);  // the last queued onto the first: two places up
    ASSERT_TRUE(waitUntil(2.0, [&] { return queueCommands(QueueAction::MoveUp).size() == 2; }));
    for (const Command& c : queueCommands(QueueAction::MoveUp)) EXPECT_EQ(c.id, 5);
    EXPECT_TRUE(queueCommands(QueueAction::MoveDown).empty());
    // The table is not changed by the drop itself (the queue's list is what it shows).
    EXPECT_EQ(view_->ids(), (std::vector<std::int64_t>{1, 2, 3, 5, 4}));
    link_.clearCommands();
    drop(2, 3);  // one down
    ASSERT_TRUE(waitUntil(2.0, [&] { return queueCommands(QueueAction::MoveDown).size() == 1; }));
    EXPECT_EQ(queueCommands(QueueAction::MoveDown).front().id, 2);
    // Its reply shown before the next drop (so that it cannot overwrite that one's message).
    ASSERT_TRUE(waitUntil(
        2.0, [&] { return view_->statusText().contains(QStringLiteral("Move 2 down: done")); }));
    link_.clearCommands();
    drop(2, 1);  // onto the active one: refused by the view, nothing sent
    QTest::qWait(200);
    EXPECT_TRUE(link_.commands().empty());
    EXPECT_TRUE(view_->statusText().contains(QStringLiteral("only queued")));
    drop(4, 2);  // history does not move
    QTest::qWait(200);
    EXPECT_TRUE(link_.commands().empty());
}

}  // namespace
}  // namespace m3::ui
