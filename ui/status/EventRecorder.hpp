#pragma once
// Writes the console's events to its EventLog, whatever page is shown: every reply the
// MachineClient reports (every page's commands, accepted or refused with the reason), every
// new alarm and every change of the machine's state from its snapshots. One per console (per
// MachineClient), living as long as the client; the status page shows what it records.
#include <QObject>
#include <QString>
#include <cstdint>
#include <deque>
#include <memory>

#include "ui/console/MachineClient.hpp"
#include "ui/status/EventLog.hpp"

namespace m3::ui {

class EventRecorder : public QObject {
    Q_OBJECT
  public:
    /// Opens the log at `path` (empty: defaultPath()). A file that is not an event log (or
    /// cannot be opened) leaves the recorder without persistence, saying why (error()); the
    /// events are still kept in memory for the pages.
    explicit EventRecorder(MachineClient& client, const QString& path = {},
                           QObject* parent = nullptr);
    ~EventRecorder() override;

    /// events.sqlite in the console's data folder (QStandardPaths::AppDataLocation), created
    /// when missing.
    static QString defaultPath();
    /// Events kept in memory (and loaded from the file at start).
    static constexpr int kKept = 500;

    const QString& path() const { return path_; }
    /// Empty while the log is written; else why not.
    const QString& error() const { return error_; }
    bool persistent() const { return log_ != nullptr; }
    /// The newest events (at most kKept), oldest first: the file's last ones at start, then
    /// everything recorded since.
    const std::deque<LoggedEvent>& recent() const { return recent_; }
    /// Records an event of the console's own (a note).
    void record(double utcUnixS, EventKind kind, const QString& text);

  signals:
    void recorded(const m3::ui::LoggedEvent& event);
    void errorChanged(const QString& error);

  private:
    void onSnapshot(const service::ServiceSnapshot& s);
    void onReply(quint64 id, const QString& what, const service::CommandReply& reply);

    QString path_;
    QString error_;
    std::unique_ptr<EventLog> log_;
    std::deque<LoggedEvent> recent_;
    std::int64_t memoryId_ = 0;
    bool haveState_ = false;
    SupervisorState lastState_ = SupervisorState::EStop;
    std::uint64_t lastAlarm_ = 0;
};

}  // namespace m3::ui

Q_DECLARE_METATYPE(m3::ui::LoggedEvent)
