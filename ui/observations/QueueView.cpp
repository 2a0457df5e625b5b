#include "ui/observations/QueueView.hpp"

#include <QDropEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QVBoxLayout>

#include "core/sky/UtcTime.hpp"

namespace m3::ui {

using service::Command;
using service::QueueAction;

QString stateLabel(obs::State state) {
    switch (state) {
        case obs::State::Queued:
            return QueueView::tr("Queued");
        case obs::State::Waiting:
            return QueueView::tr("Waiting");
        case obs::State::Slewing:
            return QueueView::tr("Slewing");
        case obs::State::Preadjusting:
            return QueueView::tr("Preadjusting");
        case obs::State::Observing:
            return QueueView::tr("Observing");
        case obs::State::Completed:
            return QueueView::tr("Completed");
        case obs::State::Aborted:
            return QueueView::tr("Aborted");
        case obs::State::Failed:
            return QueueView::tr("Failed");
        case obs::State::Skipped:
            return QueueView::tr("Skipped");
    }
    return {};
}

namespace {

QColor stateColour(obs::State state, bool held) {
    if (held) return {255, 170, 60};
    switch (state) {
        case obs::State::Queued:
            return {230, 230, 230};
        case obs::State::Waiting:
            return {190, 215, 255};
        case obs::State::Slewing:
        case obs::State::Preadjusting:
            return {255, 235, 140};
        case obs::State::Observing:
            return {140, 220, 140};
        case obs::State::Completed:
            return {200, 240, 200};
        case obs::State::Aborted:
            return {255, 200, 150};
        case obs::State::Failed:
            return {255, 150, 150};
        case obs::State::Skipped:
            return {210, 210, 210};
    }
    return {};
}

}  // namespace

void QueueTable::dropEvent(QDropEvent* event) {
    // The view is rebuilt from the queue when the moves come back: nothing is moved here (a
    // copy action, so that the drag's source does not remove its row either).
    event->setDropAction(Qt::CopyAction);
    event->accept();
    dropCurrentRowAt(event->position().toPoint());
}

void QueueTable::dropCurrentRowAt(const QPoint& viewportPos) {
    const int to = rowAt(viewportPos.y());
    const int from = currentRow();
    if (from >= 0 && from != to) emit rowDropped(from, to);
}

QPushButton* QueueView::makeButton(const char* objectName, const QString& text, const QString& tip,
                                   const QKeySequence& key) {
    auto* b = new QPushButton(text, this);
    b->setObjectName(QString::fromLatin1(objectName));
    b->setAccessibleName(text);
    if (!key.isEmpty()) {
        b->setShortcut(key);
        b->setToolTip(tr("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
    } else {
        b->setToolTip(tip);
    }
    return b;
}

QueueView::QueueView(MachineClient& client, QWidget* parent) : QWidget(parent), client_(client) {
    setObjectName(QStringLiteral("queueView"));
    setAccessibleName(tr("Observation queue"));

    table_ = new QueueTable(0, ColumnCount, this);
    table_->setObjectName(QStringLiteral("queueTable"));
    table_->setAccessibleName(tr("Queue entries"));
    table_->setToolTip(
        tr("The observation queue: drag a queued entry onto another to move it "
           "there (or Alt+Up / Alt+Down)"));
    table_->setHorizontalHeaderLabels({tr("#"), tr("ID"), tr("Source"), tr("Mode"),
                                       tr("Planned start (UTC)"), tr("State"), tr("Reason")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setDragEnabled(true);
    table_->setAcceptDrops(true);
    table_->viewport()->setAcceptDrops(true);
    table_->setDragDropMode(QAbstractItemView::InternalMove);
    table_->setDefaultDropAction(Qt::MoveAction);
    table_->setDropIndicatorShown(true);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    connect(table_, &QueueTable::rowDropped, this, &QueueView::onDropped);
    connect(table_, &QTableWidget::itemSelectionChanged, this, &QueueView::updateButtons);

    run_ = makeButton("queueRun", tr("Run queue"),
                      tr("Take the queued observations one after "
                         "another"),
                      QKeySequence(Qt::CTRL | Qt::Key_R));
    stop_ = makeButton("queueStop", tr("Stop queue"),
                       tr("Take no further observation (the running one goes on)"),
                       QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
    hold_ = makeButton("queueHold", tr("Hold"), tr("Hold the running observation"),
                       QKeySequence(Qt::Key_F7));
    resume_ = makeButton("queueResume", tr("Resume"),
                         tr("Resume the held observation where the sky is now"),
                         QKeySequence(Qt::Key_F8));
    abort_ = makeButton("queueAbort", tr("Abort…"),
                        tr("Abort the running observation: press twice to confirm"),
                        QKeySequence(Qt::Key_F9));
    up_ = makeButton("queueMoveUp", tr("Up"), tr("Move the selected queued observation up"),
                     QKeySequence(Qt::ALT | Qt::Key_Up));
    down_ = makeButton("queueMoveDown", tr("Down"), tr("Move the selected queued observation down"),
                       QKeySequence(Qt::ALT | Qt::Key_Down));
    remove_ = makeButton("queueRemove", tr("Remove"),
                         tr("Remove the selected observation from the queue"),
                         QKeySequence(Qt::ALT | Qt::Key_Delete));
    connect(run_, &QPushButton::clicked, this, &QueueView::runQueue);
    connect(stop_, &QPushButton::clicked, this, &QueueView::stopQueue);
    connect(hold_, &QPushButton::clicked, this, &QueueView::holdActive);
    connect(resume_, &QPushButton::clicked, this, &QueueView::resumeActive);
    connect(abort_, &QPushButton::clicked, this, &QueueView::abortActive);
    connect(up_, &QPushButton::clicked, this, &QueueView::moveSelectedUp);
    connect(down_, &QPushButton::clicked, this, &QueueView::moveSelectedDown);
    connect(remove_, &QPushButton::clicked, this, &QueueView::removeSelected);

    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("queueStatus"));
    status_->setAccessibleName(tr("Queue command status"));
    status_->setToolTip(
        tr("The last queue command's outcome, with the core's reason when it "
           "was refused"));
    status_->setWordWrap(true);
    runner_ = new QLabel(this);
    runner_->setObjectName(QStringLiteral("runnerStatus"));
    runner_->setAccessibleName(tr("Runner status"));
    runner_->setToolTip(tr("The queue runner: running or stopped, its phase and its last event"));
    runner_->setWordWrap(true);

    auto* edit = new QHBoxLayout;
    edit->addWidget(up_);
    edit->addWidget(down_);
    edit->addWidget(remove_);
    edit->addStretch();
    auto* control = new QHBoxLayout;
    control->addWidget(run_);
    control->addWidget(stop_);
    control->addSpacing(12);
    control->addWidget(hold_);
    control->addWidget(resume_);
    control->addWidget(abort_);
    control->addStretch();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(table_, 1);
    layout->addLayout(edit);
    layout->addLayout(control);
    layout->addWidget(runner_);
    layout->addWidget(status_);

    abortTimer_.setSingleShot(true);
    abortTimer_.setInterval(5000);
    connect(&abortTimer_, &QTimer::timeout, this, &QueueView::disarmAbort);

    connect(&client_, &MachineClient::queueChanged, this, &QueueView::setEntries);
    connect(&client_, &MachineClient::snapshotUpdated, this, &QueueView::setSnapshot);
    connect(&client_, &MachineClient::replied, this, &QueueView::onReplied);
    setEntries(client_.queueEntries());
    if (client_.haveSnapshot()) setSnapshot(client_.snapshot());
    updateButtons();
}

const obs::QueueEntry* QueueView::entry(std::int64_t id) const {
    for (const obs::QueueEntry& e : entries_)
        if (e.id == id) return &e;
    return nullptr;
}

std::int64_t QueueView::idAt(int row) const {
    const QTableWidgetItem* item = table_->item(row, Id);
    return item ? item->data(Qt::UserRole).toLongLong() : 0;
}

int QueueView::rowOf(std::int64_t id) const {
    for (int r = 0; r < table_->rowCount(); ++r)
        if (idAt(r) == id) return r;
    return -1;
}

std::int64_t QueueView::selectedId() const {
    const QList<QTableWidgetItem*> items = table_->selectedItems();
    return items.isEmpty() ? 0 : idAt(items.front()->row());
}

void QueueView::selectId(std::int64_t id) {
    const int row = rowOf(id);
    if (row < 0) {
        table_->clearSelection();
        return;
    }
    table_->setCurrentCell(row, Source);
    table_->selectRow(row);
}

QString QueueView::stateText(std::int64_t id) const {
    const int row = rowOf(id);
    return row < 0 ? QString() : table_->item(row, State)->text();
}

QString QueueView::reasonText(std::int64_t id) const {
    const int row = rowOf(id);
    return row < 0 ? QString() : table_->item(row, Reason)->text();
}

std::vector<std::int64_t> QueueView::ids() const {
    std::vector<std::int64_t> out;
    for (int r = 0; r < table_->rowCount(); ++r) out.push_back(idAt(r));
    return out;
}

void QueueView::setEntries(const QueueEntries& entries) {
    const std::int64_t selected = selectedId();
    entries_ = entries;
    const bool held = snapshot_.state == SupervisorState::Holding;
    const QSignalBlocker block(table_);
    table_->setRowCount(static_cast<int>(entries_.size()));
    for (int r = 0; r < static_cast<int>(entries_.size()); ++r) {
        const obs::QueueEntry& e = entries_[static_cast<std::size_t>(r)];
        const bool isHeld = held && obs::isActive(e.state) && e.id == snapshot_.activeId;
        const auto set = [&](int column, const QString& text) {
            QTableWidgetItem* item = table_->item(r, column);
            if (item == nullptr) {
                item = new QTableWidgetItem;
                table_->setItem(r, column, item);
            }
            item->setText(text);
            item->setToolTip(text);
            item->setBackground(QBrush());
            return item;
        };
        set(Position, e.position > 0 ? QString::number(e.position) : QStringLiteral("–"));
        set(Id, QString::number(e.id))->setData(Qt::UserRole, QVariant::fromValue<qlonglong>(e.id));
        set(Source, QString::fromStdString(e.observation.source.name));
        set(Mode, QString::fromLatin1(obs::toString(e.observation.mode)));
        set(PlannedStart, e.plannedStartUnixS > 0.0
                              ? QString::fromStdString(sky::formatIso8601(e.plannedStartUnixS))
                              : QString());
        QString state = stateLabel(e.state);
        if (isHeld) state = tr("%1 (held)").arg(state);
        set(State, state)->setBackground(stateColour(e.state, isHeld));
        set(Reason, isHeld ? QString::fromUtf8(snapshot_.stopReason.c_str())
                           : QString::fromStdString(e.reason));
    }
    if (selected != 0) selectId(selected);
    updateButtons();
}

void QueueView::setSnapshot(const service::ServiceSnapshot& snapshot) {
    const bool heldBefore = snapshot_.state == SupervisorState::Holding;
    snapshot_ = snapshot;
    const bool held = snapshot_.state == SupervisorState::Holding;
    QString text = snapshot_.queueRunning ? tr("Queue running") : tr("Queue stopped");
    text += tr(" · runner %1").arg(QString::fromLatin1(obs::toString(snapshot_.runnerPhase)));
    if (snapshot_.activeId != 0)
        text += tr(" · observation %1 %2%3")
                    .arg(snapshot_.activeId)
                    .arg(stateLabel(snapshot_.activeState))
                    .arg(held ? tr(" (held)") : QString());
    if (!snapshot_.runnerEvent.empty())
        text += QStringLiteral(" · ") + QString::fromUtf8(snapshot_.runnerEvent.c_str());
    if (!snapshot_.haltReason.empty())
        text += tr(" · halted: %1").arg(QString::fromUtf8(snapshot_.haltReason.c_str()));
    if (runner_->text() != text) runner_->setText(text);
    if (held != heldBefore) setEntries(entries_);  // the held mark and its reason
    updateButtons();
}

void QueueView::updateButtons() {
    const service::ServiceSnapshot& s = snapshot_;
    const bool have = client_.haveSnapshot() || s.sequence != 0;
    const bool active = s.activeId != 0;
    const bool held = s.state == SupervisorState::Holding;
    run_->setEnabled(have && !s.queueRunning);
    stop_->setEnabled(have && s.queueRunning);
    hold_->setEnabled(active && s.runnerPhase == obs::RunnerPhase::Moving && !held);
    resume_->setEnabled(active && held);
    abort_->setEnabled(active);
    if (!active && abortArmed_) disarmAbort();

    const std::int64_t id = selectedId();
    const obs::QueueEntry* e = entry(id);
    bool canUp = false, canDown = false;
    if (e != nullptr && e->state == obs::State::Queued) {
        for (std::size_t k = 0; k < entries_.size(); ++k) {
            if (entries_[k].id != id) continue;
            canUp = k > 0 && entries_[k - 1].state == obs::State::Queued;
            canDown = k + 1 < entries_.size() && entries_[k + 1].state == obs::State::Queued;
        }
    }
    up_->setEnabled(canUp);
    down_->setEnabled(canDown);
    remove_->setEnabled(e != nullptr && !obs::isActive(e->state));
}

void QueueView::showStatus(const QString& text, bool error) {
    status_->setText(text);
    status_->setStyleSheet(error ? QStringLiteral("color: #b00000;") : QString());
}

void QueueView::send(const Command& command, const QString& what) {
    pending_.insert(client_.send(command, what));
}

void QueueView::onReplied(quint64 id, const QString& what, const service::CommandReply& reply) {
    if (!pending_.remove(id)) return;
    if (reply.accepted) {
        showStatus(tr("%1: done").arg(what), false);
    } else {
        showStatus(tr("%1 refused: %2").arg(what, QString::fromStdString(reply.reason)), true);
        emit refused(what, QString::fromStdString(reply.reason));
    }
}

void QueueView::runQueue() {
    send(Command::queueAction(QueueAction::Run), tr("Run queue"));
}
void QueueView::stopQueue() {
    send(Command::queueAction(QueueAction::Stop), tr("Stop queue"));
}
void QueueView::holdActive() {
    send(Command::queueAction(QueueAction::Hold), tr("Hold"));
}
void QueueView::resumeActive() {
    send(Command::queueAction(QueueAction::Resume), tr("Resume"));
}

void QueueView::abortActive() {
    if (!abortArmed_) {
        abortArmed_ = true;
        abort_->setText(tr("Confirm abort"));
        abort_->setAccessibleName(tr("Confirm abort"));
        abort_->setStyleSheet(QStringLiteral("background: #d03030; color: white;"));
        showStatus(
            tr("Press Abort again within 5 s to abort observation %1").arg(snapshot_.activeId),
            false);
        abortTimer_.start();
        return;
    }
    disarmAbort();
    Command c = Command::queueAction(QueueAction::Abort);
    c.reason = "aborted by the operator";
    send(c, tr("Abort"));
}

void QueueView::disarmAbort() {
    abortArmed_ = false;
    abortTimer_.stop();
    abort_->setText(tr("Abort…"));
    abort_->setAccessibleName(tr("Abort…"));
    abort_->setStyleSheet(QString());
}

void QueueView::moveSelectedUp() {
    const std::int64_t id = selectedId();
    if (id == 0) return;
    send(Command::queueAction(QueueAction::MoveUp, id), tr("Move %1 up").arg(id));
}

void QueueView::moveSelectedDown() {
    const std::int64_t id = selectedId();
    if (id == 0) return;
    send(Command::queueAction(QueueAction::MoveDown, id), tr("Move %1 down").arg(id));
}

void QueueView::removeSelected() {
    const std::int64_t id = selectedId();
    if (id == 0) return;
    send(Command::queueAction(QueueAction::Remove, id), tr("Remove %1").arg(id));
}

bool QueueView::moveEntryOnto(std::int64_t id, std::int64_t targetId) {
    int from = -1, to = -1, k = 0;
    for (const obs::QueueEntry& e : entries_) {
        if (e.state != obs::State::Queued) continue;
        if (e.id == id) from = k;
        if (e.id == targetId) to = k;
        ++k;
    }
    if (from < 0 || to < 0) {
        showStatus(tr("Move refused: only queued observations move, among themselves"), true);
        return false;
    }
    const QueueAction action = to < from ? QueueAction::MoveUp : QueueAction::MoveDown;
    for (int n = 0; n < std::abs(to - from); ++n)
        send(Command::queueAction(action, id),
             (action == QueueAction::MoveUp ? tr("Move %1 up") : tr("Move %1 down")).arg(id));
    return true;
}

void QueueView::onDropped(int fromRow, int toRow) {
    const std::int64_t id = idAt(fromRow);
    std::int64_t target = 0;
    if (toRow >= 0) {
        target = idAt(toRow);
    } else {
        for (const obs::QueueEntry& e : entries_)
            if (e.state == obs::State::Queued) target = e.id;  // the last queued
    }
    if (id != 0 && target != 0 && id != target) moveEntryOnto(id, target);
}

}  // namespace m3::ui
