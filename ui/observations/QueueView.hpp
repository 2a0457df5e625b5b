#pragma once
// The observation queue as the operator sees and edits it: each entry's place, source, mode,
// planned start, state (coloured) and reason; reordered by drag and drop or Up/Down, removed;
// the queue run and stopped; the running observation held, resumed and aborted (abort asks
// for a second press). Everything goes through MachineClient; a refused command shows the
// core's reason. Refreshed from MachineClient::queueChanged and the snapshots.
#include <QLabel>
#include <QPushButton>
#include <QSet>
#include <QTableWidget>
#include <QTimer>
#include <QWidget>
#include <cstdint>
#include <optional>

#include "ui/console/MachineClient.hpp"

namespace m3::ui {

/// The table, with its drop turned into a request to move the dragged entry.
class QueueTable : public QTableWidget {
    Q_OBJECT
  public:
    using QTableWidget::QTableWidget;
    /// What a drop at a point of the viewport does with the current row (dropEvent calls it;
    /// tests too, as an offscreen platform has no drag and drop to drive).
    void dropCurrentRowAt(const QPoint& viewportPos);
  signals:
    /// A row dragged onto another (toRow -1: below the last).
    void rowDropped(int fromRow, int toRow);

  protected:
    void dropEvent(QDropEvent* event) override;
};

class QueueView : public QWidget {
    Q_OBJECT
  public:
    enum Column { Position, Id, Source, Mode, PlannedStart, State, Reason, ColumnCount };

    explicit QueueView(MachineClient& client, QWidget* parent = nullptr);

    QueueTable* table() const { return table_; }
    /// The entry shown in a row (0 for none).
    std::int64_t idAt(int row) const;
    int rowOf(std::int64_t id) const;
    std::int64_t selectedId() const;
    void selectId(std::int64_t id);
    /// The texts a row shows (for tests and the accessibility tree).
    QString stateText(std::int64_t id) const;
    QString reasonText(std::int64_t id) const;
    /// Ids in table order.
    std::vector<std::int64_t> ids() const;
    /// The last refusal or confirmation shown.
    QString statusText() const { return status_->text(); }
    bool abortArmed() const { return abortArmed_; }

  public slots:
    void setEntries(const m3::ui::QueueEntries& entries);
    void setSnapshot(const m3::service::ServiceSnapshot& snapshot);
    void runQueue();
    void stopQueue();
    void holdActive();
    void resumeActive();
    /// First press arms (the button asks for confirmation for 5 s), the second aborts.
    void abortActive();
    void moveSelectedUp();
    void moveSelectedDown();
    void removeSelected();
    /// Moves a queued entry to the place of another queued one (what a drop does): as many
    /// MoveUp / MoveDown commands as it takes. False (with the reason shown) when either is
    /// not queued.
    bool moveEntryOnto(std::int64_t id, std::int64_t targetId);

  signals:
    /// A command of this view came back refused (what, the core's reason).
    void refused(const QString& what, const QString& reason);

  private:
    void send(const service::Command& command, const QString& what);
    void onReplied(quint64 id, const QString& what, const service::CommandReply& reply);
    void onDropped(int fromRow, int toRow);
    void disarmAbort();
    void updateButtons();
    void showStatus(const QString& text, bool error);
    const obs::QueueEntry* entry(std::int64_t id) const;
    QPushButton* makeButton(const char* objectName, const QString& text, const QString& tip,
                            const QKeySequence& key);

    MachineClient& client_;
    QueueTable* table_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* runner_ = nullptr;
    QPushButton* run_ = nullptr;
    QPushButton* stop_ = nullptr;
    QPushButton* hold_ = nullptr;
    QPushButton* resume_ = nullptr;
    QPushButton* abort_ = nullptr;
    QPushButton* up_ = nullptr;
    QPushButton* down_ = nullptr;
    QPushButton* remove_ = nullptr;
    QTimer abortTimer_;
    bool abortArmed_ = false;
    QueueEntries entries_;
    service::ServiceSnapshot snapshot_{};
    QSet<quint64> pending_;
};

/// "Queued", "Observing", ... as shown in the table.
QString stateLabel(obs::State state);

}  // namespace m3::ui
