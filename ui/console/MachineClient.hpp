#pragma once
// The console's one way to the machine (issue 10): a client of the machine service's link
// (core/service/MachineLink.hpp). The GUI never calls the models or the devices; it reads the
// newest snapshot and the plotted series on a frame timer (lock-free reads: a triple buffer and
// an SPSC ring) and sends commands that come back, as queued signals, accepted or refused with
// the core's reason.
//
// Commands are executed by worker objects on their own QThreads (Qt's worker pattern): one for
// the machine's commands (operator commands, runner commands, jogs: executed between two
// control cycles, microseconds to milliseconds) and one for the queue's edits (an add is
// checked against the sky: up to a second). Two, so that a hold is never queued behind an
// add's check. The e-stop does not wait for either: it is the link's lock-free flag, set on the
// GUI thread at once.
#include <QObject>
#include <QString>
#include <QThread>
#include <QTimer>
#include <cstdint>
#include <vector>

#include "core/service/MachineLink.hpp"

namespace m3::ui {

using SeriesBatch = std::vector<service::SeriesSample>;
using QueueEntries = std::vector<obs::QueueEntry>;

class CommandWorker;

class MachineClient : public QObject {
    Q_OBJECT
  public:
    /// The link must outlive the client. Starts polling at once.
    explicit MachineClient(service::MachineLink& link, QObject* parent = nullptr);
    ~MachineClient() override;

    service::MachineLink& link() { return link_; }
    const Config& config() const { return link_.config(); }
    /// The newest snapshot received (default-constructed before the first: sequence 0).
    const service::ServiceSnapshot& snapshot() const { return snapshot_; }
    bool haveSnapshot() const { return snapshot_.sequence != 0; }
    const QueueEntries& queueEntries() const { return queue_; }

    /// Sends a command; its reply arrives as replied(id, ...). `what` names it for the log
    /// ("enable", "add 3C 286 track").
    std::uint64_t send(const service::Command& command, const QString& what);
    /// E-stop now, from the GUI thread, whatever is pending (also sent as a command so that a
    /// reply and a log line follow).
    void eStop();
    /// Re-reads the queue's entries (on the queue worker); queueChanged follows.
    void refreshQueue();
    /// Polls this often (default 30 Hz: the snapshots' own rate).
    void setPollIntervalMs(int ms) { poll_.setInterval(ms); }

  signals:
    void snapshotUpdated(const m3::service::ServiceSnapshot& snapshot);
    /// Every sample since the last batch, in order (full rate).
    void seriesArrived(const m3::ui::SeriesBatch& samples);
    void replied(quint64 id, const QString& what, const m3::service::CommandReply& reply);
    void queueChanged(const m3::ui::QueueEntries& entries);

    // To the workers (queued).
    void executeOnMachine(quint64 id, const QString& what, const m3::service::Command& command);
    void executeOnQueue(quint64 id, const QString& what, const m3::service::Command& command);
    void listQueue();

  private:
    void poll();
    void onReply(quint64 id, const QString& what, const m3::service::CommandReply& reply,
                 bool queueEdit);

    service::MachineLink& link_;
    service::ServiceSnapshot snapshot_{};
    QueueEntries queue_;
    SeriesBatch batch_;
    QTimer poll_;
    QThread machineThread_;
    QThread queueThread_;
    CommandWorker* machineWorker_ = nullptr;
    CommandWorker* queueWorker_ = nullptr;
    std::uint64_t nextId_ = 1;
    /// What the runner said last: a change re-reads the queue (its states follow the runner).
    std::int64_t lastActiveId_ = -1;
    int lastActiveState_ = -1;
    bool lastQueueRunning_ = false;
};

/// Executes commands on the link from its own thread and reports each reply.
class CommandWorker : public QObject {
    Q_OBJECT
  public:
    explicit CommandWorker(service::MachineLink& link) : link_(link) {}
  public slots:
    void execute(quint64 id, const QString& what, const m3::service::Command& command);
    void list();
  signals:
    void done(quint64 id, const QString& what, const m3::service::CommandReply& reply);
    void listed(const m3::ui::QueueEntries& entries);

  private:
    service::MachineLink& link_;
};

}  // namespace m3::ui

Q_DECLARE_METATYPE(m3::service::Command)
Q_DECLARE_METATYPE(m3::service::CommandReply)
Q_DECLARE_METATYPE(m3::service::ServiceSnapshot)
Q_DECLARE_METATYPE(m3::ui::SeriesBatch)
Q_DECLARE_METATYPE(m3::ui::QueueEntries)
