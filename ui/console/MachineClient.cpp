#include "ui/console/MachineClient.hpp"

#include <exception>

namespace m3::ui {

void CommandWorker::execute(quint64 id, const QString& what, const service::Command& command) {
    service::CommandReply reply;
    try {
        reply = link_.submit(command).get();
    } catch (const std::exception& e) {
        reply.accepted = false;
        reply.reason = e.what();
    }
    emit done(id, what, reply);
}

void CommandWorker::list() {
    QueueEntries entries;
    try {
        entries = link_.queueEntries();
    } catch (const std::exception&) {
        return;  // the queue's file went away: keep showing the last list
    }
    emit listed(entries);
}

MachineClient::MachineClient(service::MachineLink& link, QObject* parent)
    : QObject(parent), link_(link) {
    qRegisterMetaType<service::Command>();
    qRegisterMetaType<service::CommandReply>();
    qRegisterMetaType<service::ServiceSnapshot>();
    qRegisterMetaType<SeriesBatch>();
    qRegisterMetaType<QueueEntries>();

    machineWorker_ = new CommandWorker(link_);
    machineWorker_->moveToThread(&machineThread_);
    queueWorker_ = new CommandWorker(link_);
    queueWorker_->moveToThread(&queueThread_);
    connect(&machineThread_, &QThread::finished, machineWorker_, &QObject::deleteLater);
    connect(&queueThread_, &QThread::finished, queueWorker_, &QObject::deleteLater);
    connect(this, &MachineClient::executeOnMachine, machineWorker_, &CommandWorker::execute);
    connect(this, &MachineClient::executeOnQueue, queueWorker_, &CommandWorker::execute);
    connect(this, &MachineClient::listQueue, queueWorker_, &CommandWorker::list);
    connect(machineWorker_, &CommandWorker::done, this,
            [this](quint64 id, const QString& what, const service::CommandReply& reply) {
                onReply(id, what, reply, false);
            });
    connect(queueWorker_, &CommandWorker::done, this,
            [this](quint64 id, const QString& what, const service::CommandReply& reply) {
                onReply(id, what, reply, true);
            });
    connect(queueWorker_, &CommandWorker::listed, this, [this](const QueueEntries& entries) {
        queue_ = entries;
        emit queueChanged(queue_);
    });
    machineThread_.setObjectName("console-commands");
    queueThread_.setObjectName("console-queue");
    machineThread_.start();
    queueThread_.start();

    batch_.reserve(4096);
    poll_.setInterval(33);
    connect(&poll_, &QTimer::timeout, this, &MachineClient::poll);
    poll_.start();
    refreshQueue();
}

MachineClient::~MachineClient() {
    poll_.stop();
    machineThread_.quit();
    queueThread_.quit();
    machineThread_.wait();
    queueThread_.wait();
}

std::uint64_t MachineClient::send(const service::Command& command, const QString& what) {
    const std::uint64_t id = nextId_++;
    if (command.kind == service::Command::Kind::Queue && command.queue >= service::QueueAction::Add)
        emit executeOnQueue(id, what, command);
    else
        emit executeOnMachine(id, what, command);
    return id;
}

void MachineClient::eStop() {
    link_.eStop();
    send(service::Command::operatorCommand(OperatorCommand::EStop), tr("E-stop"));
}

void MachineClient::refreshQueue() {
    emit listQueue();
}

void MachineClient::onReply(quint64 id, const QString& what, const service::CommandReply& reply,
                            bool queueEdit) {
    emit replied(id, what, reply);
    if (queueEdit || reply.accepted) refreshQueue();
}

void MachineClient::poll() {
    batch_.clear();
    link_.drainSeriesInto([this](const service::SeriesSample& s) { batch_.push_back(s); });
    if (!batch_.empty()) emit seriesArrived(batch_);

    service::ServiceSnapshot next;
    if (!link_.latest(next) || next.sequence == snapshot_.sequence) return;
    snapshot_ = next;
    const int activeState = static_cast<int>(snapshot_.activeState);
    if (snapshot_.activeId != lastActiveId_ || activeState != lastActiveState_ ||
        snapshot_.queueRunning != lastQueueRunning_) {
        lastActiveId_ = snapshot_.activeId;
        lastActiveState_ = activeState;
        lastQueueRunning_ = snapshot_.queueRunning;
        refreshQueue();
    }
    emit snapshotUpdated(snapshot_);
}

}  // namespace m3::ui
