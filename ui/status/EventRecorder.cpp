#include "ui/status/EventRecorder.hpp"

#include <QDir>
#include <QStandardPaths>
#include <exception>

namespace m3::ui {
namespace {

QString severityText(AlarmSeverity s) {
    switch (s) {
        case AlarmSeverity::Warning:
            return EventRecorder::tr("warning");
        case AlarmSeverity::Hold:
            return EventRecorder::tr("hold");
        case AlarmSeverity::Fault:
            return EventRecorder::tr("fault");
        case AlarmSeverity::Emergency:
            return EventRecorder::tr("emergency");
    }
    return {};
}

}  // namespace

QString EventRecorder::defaultPath() {
    QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    if (folder.isEmpty()) folder = QDir::homePath() + QStringLiteral("/.m3-console");
    QDir().mkpath(folder);
    return folder + QStringLiteral("/events.sqlite");
}

EventRecorder::EventRecorder(MachineClient& client, const QString& path, QObject* parent)
    : QObject(parent), path_(path.isEmpty() ? defaultPath() : path) {
    qRegisterMetaType<LoggedEvent>();
    try {
        log_ = std::make_unique<EventLog>(path_.toStdString());
        for (LoggedEvent& e : log_->recent(kKept)) recent_.push_back(std::move(e));
    } catch (const std::exception& e) {
        log_.reset();
        error_ = QString::fromStdString(e.what());
    }
    connect(&client, &MachineClient::snapshotUpdated, this, &EventRecorder::onSnapshot);
    connect(&client, &MachineClient::replied, this, &EventRecorder::onReply);
    if (client.haveSnapshot()) onSnapshot(client.snapshot());
}

EventRecorder::~EventRecorder() = default;

void EventRecorder::record(double utcUnixS, EventKind kind, const QString& text) {
    LoggedEvent e;
    e.utcUnixS = utcUnixS;
    e.kind = kind;
    e.text = text.toStdString();
    if (log_) {
        try {
            e.id = log_->append(utcUnixS, kind, e.text);
        } catch (const std::exception& failure) {
            log_.reset();
            error_ = QString::fromStdString(failure.what());
            emit errorChanged(error_);
        }
    }
    if (e.id == 0) e.id = --memoryId_;  // not in the file: negative ids
    recent_.push_back(e);
    while (recent_.size() > static_cast<std::size_t>(kKept)) recent_.pop_front();
    emit recorded(e);
}

void EventRecorder::onReply(quint64, const QString& what, const service::CommandReply& reply) {
    record(reply.utcUnixS, EventKind::Command,
           reply.accepted ? tr("%1: accepted (state %2)")
                                .arg(what, QString::fromLatin1(toString(reply.stateAfter)))
                          : tr("%1: refused: %2").arg(what, QString::fromStdString(reply.reason)));
}

void EventRecorder::onSnapshot(const service::ServiceSnapshot& s) {
    if (!haveState_ || s.state != lastState_) {
        QString text = haveState_ ? tr("state %1 → %2")
                                        .arg(QString::fromLatin1(toString(lastState_)),
                                             QString::fromLatin1(toString(s.state)))
                                  : tr("state %1").arg(QString::fromLatin1(toString(s.state)));
        if (!s.stopReason.empty() &&
            (s.state == SupervisorState::EStop || s.state == SupervisorState::Fault ||
             s.state == SupervisorState::Holding))
            text += tr(" (%1)").arg(QString::fromUtf8(s.stopReason.c_str()));
        record(s.utcUnixS, EventKind::State, text);
        haveState_ = true;
        lastState_ = s.state;
    }
    for (int k = 0; k < s.alarmListCount; ++k) {
        const service::AlarmEntry& a = s.alarmList[static_cast<std::size_t>(k)];
        if (a.sequence <= lastAlarm_) continue;
        record(a.utcUnixS, EventKind::Alarm,
               tr("alarm %1 (%2, %3%4): %5")
                   .arg(a.sequence)
                   .arg(severityText(a.severity), QString::fromLatin1(toString(a.code)),
                        a.axis > 0 ? tr(", axis %1").arg(a.axis) : QString(),
                        QString::fromUtf8(a.text.c_str())));
        lastAlarm_ = a.sequence;
    }
}

}  // namespace m3::ui
