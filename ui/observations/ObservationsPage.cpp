#include "ui/observations/ObservationsPage.hpp"

#include <QDateTime>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QShortcut>
#include <QSplitter>
#include <QVBoxLayout>
#include <cmath>

#include "core/sky/UtcTime.hpp"

namespace m3::ui {

using service::Command;

namespace {

/// As the catalogue matches names: case, spaces, '_' and '-' ignored.
QString nameKey(const QString& name) {
    QString out;
    for (const QChar c : name)
        if (c != QLatin1Char(' ') && c != QLatin1Char('_') && c != QLatin1Char('-'))
            out += c.toLower();
    return out;
}

template <typename W>
W* named(W* w, const char* objectName, const QString& accessible, const QString& tip) {
    w->setObjectName(QString::fromLatin1(objectName));
    w->setAccessibleName(accessible);
    w->setToolTip(tip);
    return w;
}

QDoubleSpinBox* doubleSpin(double lo, double hi, double value, int decimals, double step,
                           const QString& suffix) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setSingleStep(step);
    s->setValue(value);
    s->setSuffix(suffix);
    return s;
}

QComboBox* frameCombo() {
    auto* c = new QComboBox;
    c->addItem(QObject::tr("RA/Dec"), QStringLiteral("radec"));
    c->addItem(QObject::tr("Az/El"), QStringLiteral("azel"));
    return c;
}

}  // namespace

ObservationsPage::ObservationsPage(MachineClient& client, const sky::Catalogue& catalogue,
                                   QWidget* parent)
    : QWidget(parent), client_(client) {
    qRegisterMetaType<sky::SourceCoordinates>();
    qRegisterMetaType<obs::Observation>();
    qRegisterMetaType<VisibilityCurve>();
    qRegisterMetaType<PathPreview>();
    qRegisterMetaType<FeedPoints>();
    setObjectName(QStringLiteral("observationsPage"));
    setAccessibleName(tr("Observations"));

    worker_ = new ObservationsWorker(client_.config(), client_.link().sky());
    worker_->moveToThread(&workerThread_);
    connect(&workerThread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(this, &ObservationsPage::requestVisibility, worker_,
            &ObservationsWorker::computeVisibility);
    connect(this, &ObservationsPage::requestPreview, worker_, &ObservationsWorker::computePreview);
    connect(worker_, &ObservationsWorker::visibilityReady, this, &ObservationsPage::onVisibility);
    connect(worker_, &ObservationsWorker::previewReady, this, &ObservationsPage::onPreview);
    workerThread_.setObjectName(QStringLiteral("console-observations"));
    workerThread_.start();

    for (const sky::CatalogueEntry& e : catalogue.entries()) sources_.push_back({e, false});

    queue_ = new QueueView(client_, this);
    auto* top = new QSplitter(Qt::Horizontal);
    top->addWidget(buildSources());
    top->addWidget(buildForm());
    top->setStretchFactor(1, 1);
    auto* all = new QSplitter(Qt::Vertical);
    all->addWidget(top);
    all->addWidget(queue_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(all);

    auto* find = new QShortcut(QKeySequence::Find, this);
    connect(find, &QShortcut::activated, this, [this] {
        search_->setFocus();
        search_->selectAll();
    });

    connect(&client_, &MachineClient::replied, this, &ObservationsPage::onReplied);
    connect(&client_, &MachineClient::snapshotUpdated, this, &ObservationsPage::onSnapshot);
    updateModeParams();
    updateStartField();
    add_->setEnabled(false);  // until a source is selected
    preview_->setEnabled(false);
}

ObservationsPage::~ObservationsPage() {
    workerThread_.quit();
    workerThread_.wait();
}

QWidget* ObservationsPage::buildSources() {
    auto* box = new QGroupBox(tr("Sources"));
    box->setObjectName(QStringLiteral("sourcesBox"));
    search_ = named(new QLineEdit, "sourceSearch", tr("Search sources"),
                    tr("Filter the catalogue by name, coordinates, type or notes (Ctrl+F)"));
    search_->setPlaceholderText(tr("Search (name, RA/Dec, type, notes)"));
    search_->setClearButtonEnabled(true);
    connect(search_, &QLineEdit::textChanged, this, &ObservationsPage::setFilter);

    list_ = named(new QTreeWidget, "sourceList", tr("Source list"),
                  tr("The catalogue's sources and those given by coordinates; select one to see "
                     "its visibility"));
    list_->setColumnCount(5);
    list_->setHeaderLabels({tr("Name"), tr("RA (deg)"), tr("Dec (deg)"), tr("Type"), tr("Notes")});
    list_->setRootIsDecorated(false);
    list_->setSelectionMode(QAbstractItemView::SingleSelection);
    list_->setAllColumnsShowFocus(true);
    for (const SourceRow& row : sources_) addSourceRow(row);
    list_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    connect(list_, &QTreeWidget::itemSelectionChanged, this, &ObservationsPage::onSourceSelected);

    auto* coords = new QGroupBox(tr("Add by coordinates (ICRS J2000, degrees)"));
    coords->setObjectName(QStringLiteral("coordinatesBox"));
    coordName_ = named(new QLineEdit, "coordName", tr("Source name"),
                       tr("The new source's name (empty: named by its coordinates)"));
    coordRa_ = named(new QLineEdit, "coordRa", tr("Right ascension"),
                     tr("Right ascension in degrees, 0 <= RA < 360 (as m3ctl --ra)"));
    coordDec_ = named(new QLineEdit, "coordDec", tr("Declination"),
                      tr("Declination in degrees, -90 .. 90 (as m3ctl --dec)"));
    coordAdd_ =
        named(new QPushButton(tr("Add source")), "coordAdd", tr("Add source by coordinates"),
              tr("Put the source into the list and select it (Return in a field)"));
    coordError_ = named(new QLabel, "coordError", tr("Coordinate error"),
                        tr("Why the coordinates were refused"));
    coordError_->setWordWrap(true);
    coordError_->setStyleSheet(QStringLiteral("color: #b00000;"));
    connect(coordAdd_, &QPushButton::clicked, this, &ObservationsPage::addSourceByCoordinates);
    for (QLineEdit* e : {coordName_, coordRa_, coordDec_})
        connect(e, &QLineEdit::returnPressed, this, &ObservationsPage::addSourceByCoordinates);
    auto* form = new QFormLayout(coords);
    form->addRow(tr("Name"), coordName_);
    form->addRow(tr("RA"), coordRa_);
    form->addRow(tr("Dec"), coordDec_);
    form->addRow(coordAdd_);
    form->addRow(coordError_);

    auto* layout = new QVBoxLayout(box);
    layout->addWidget(search_);
    layout->addWidget(list_, 1);
    layout->addWidget(coords);
    return box;
}

QWidget* ObservationsPage::buildForm() {
    auto* box = new QWidget;
    plot_ = new VisibilityPlot;
    visibilitySummary_ = named(new QLabel, "visibilitySummary", tr("Visibility summary"),
                               tr("The windows in which the selected source may be observed"));
    visibilitySummary_->setWordWrap(true);

    auto* obsBox = new QGroupBox(tr("Observation"));
    mode_ = named(new QComboBox, "modeCombo", tr("Observing mode"),
                  tr("track: hold the source; drift: park the feed where it passes; on-off: on and "
                     "off the source in turn; OTF: an on-the-fly map"));
    mode_->addItem(tr("Track"), static_cast<int>(obs::Mode::Track));
    mode_->addItem(tr("Drift"), static_cast<int>(obs::Mode::Drift));
    mode_->addItem(tr("On-off"), static_cast<int>(obs::Mode::OnOff));
    mode_->addItem(tr("OTF map"), static_cast<int>(obs::Mode::Otf));
    connect(mode_, &QComboBox::currentIndexChanged, this, &ObservationsPage::updateModeParams);

    startKind_ = named(new QComboBox, "startKind", tr("Start"),
                       tr("When the observation starts: now plus the margin (the machine's UTC), "
                          "at a UTC instant, or as soon as the source is visible"));
    startKind_->addItem(tr("Now + margin"), static_cast<int>(StartKind::NowPlusMargin));
    startKind_->addItem(tr("At UTC"), static_cast<int>(StartKind::AtUtc));
    startKind_->addItem(tr("As soon as visible"), static_cast<int>(StartKind::WhenVisible));
    connect(startKind_, &QComboBox::currentIndexChanged, this, &ObservationsPage::updateStartField);
    startMargin_ = named(new QSpinBox, "startMargin", tr("Start margin"),
                         tr("Seconds from now to the start (room for the slew and the "
                            "preadjustment)"));
    startMargin_->setRange(0, 86400);
    startMargin_->setValue(120);
    startMargin_->setSuffix(tr(" s"));
    connect(startMargin_, &QSpinBox::valueChanged, this, &ObservationsPage::updateStartField);
    startUtc_ = named(new QLineEdit, "startUtc", tr("Start UTC"),
                      tr("ISO 8601 with its zone, e.g. 2026-12-18T01:05:00Z (a time without a "
                         "zone is refused)"));
    duration_ = named(doubleSpin(1.0, 86400.0, 60.0, 1, 10.0, tr(" s")), "duration", tr("Duration"),
                      tr("Seconds on source (on-off: all phases; OTF: the window the map must "
                         "fit in)"));

    modeParams_ = named(new QStackedWidget, "modeParams", tr("Mode parameters"),
                        tr("The parameters of the chosen mode"));
    modeParams_->addWidget(new QLabel(tr("No further parameters")));
    auto* onoff = new QWidget;
    offOffset_ = named(doubleSpin(-10.0, 10.0, 1.0, 3, 0.1, tr("°")), "offOffset", tr("Off offset"),
                       tr("The off position's offset from the source (deg, a "
                          "true angle; not 0)"));
    offFrame_ = named(frameCombo(), "offFrame", tr("Off frame"),
                      tr("Offset in RA (RA/Dec) or in azimuth (Az/El)"));
    cycles_ = named(new QSpinBox, "cycles", tr("Cycles"), tr("On + off pairs"));
    cycles_->setRange(1, 100);
    cycles_->setValue(2);
    auto* onoffForm = new QFormLayout(onoff);
    onoffForm->addRow(tr("Off offset"), offOffset_);
    onoffForm->addRow(tr("Off frame"), offFrame_);
    onoffForm->addRow(tr("Cycles"), cycles_);
    modeParams_->addWidget(onoff);
    auto* otf = new QWidget;
    mapFrame_ = named(frameCombo(), "mapFrame", tr("Map frame"),
                      tr("Rows along RA (RA/Dec) or azimuth (Az/El)"));
    mapWidth_ = named(doubleSpin(0.001, 10.0, 0.5, 3, 0.1, tr("°")), "mapWidth", tr("Map width"),
                      tr("Extent along the rows (deg)"));
    mapHeight_ = named(doubleSpin(0.001, 10.0, 0.5, 3, 0.1, tr("°")), "mapHeight", tr("Map height"),
                       tr("Extent across the rows (deg)"));
    rowSpacing_ = named(doubleSpin(0.0001, 10.0, 0.1, 4, 0.01, tr("°")), "rowSpacing",
                        tr("Row spacing"), tr("Between rows (deg)"));
    scanSpeed_ = named(doubleSpin(0.0001, 1.0, 0.01, 4, 0.001, tr("°/s")), "scanSpeed",
                       tr("Scan speed"), tr("Along a row (deg/s on the sky)"));
    auto* otfForm = new QFormLayout(otf);
    otfForm->addRow(tr("Frame"), mapFrame_);
    otfForm->addRow(tr("Width"), mapWidth_);
    otfForm->addRow(tr("Height"), mapHeight_);
    otfForm->addRow(tr("Row spacing"), rowSpacing_);
    otfForm->addRow(tr("Scan speed"), scanSpeed_);
    modeParams_->addWidget(otf);

    preview_ = named(new QPushButton(tr("Preview path")), "previewPath", tr("Preview path"),
                     tr("Show the feed's path for this observation in the 3D view (Ctrl+P)"));
    preview_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
    add_ = named(new QPushButton(tr("Add to queue")), "addToQueue", tr("Add to queue"),
                 tr("Add the observation at the end of the queue; the core checks it "
                    "(Ctrl+Return)"));
    add_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return));
    connect(preview_, &QPushButton::clicked, this, &ObservationsPage::previewSelected);
    connect(add_, &QPushButton::clicked, this, &ObservationsPage::addToQueue);
    previewStatus_ =
        named(new QLabel, "previewStatus", tr("Preview status"), tr("The preview's outcome"));
    previewStatus_->setWordWrap(true);
    addStatus_ = named(new QLabel, "addStatus", tr("Add status"),
                       tr("The add's outcome, with the core's reason when it was refused"));
    addStatus_->setWordWrap(true);

    auto* start = new QHBoxLayout;
    start->addWidget(startKind_);
    start->addWidget(startMargin_);
    start->addWidget(startUtc_, 1);
    auto* form = new QFormLayout(obsBox);
    form->addRow(tr("Mode"), mode_);
    form->addRow(tr("Start"), start);
    form->addRow(tr("Duration"), duration_);
    form->addRow(modeParams_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(preview_);
    buttons->addWidget(add_);
    buttons->addStretch();
    form->addRow(buttons);
    form->addRow(previewStatus_);
    form->addRow(addStatus_);

    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(plot_, 1);
    layout->addWidget(visibilitySummary_);
    layout->addWidget(obsBox);
    return box;
}

void ObservationsPage::addSourceRow(const SourceRow& row) {
    const sky::SourceCoordinates& c = row.entry.coordinates;
    auto* item = new QTreeWidgetItem(list_);
    item->setText(0, QString::fromStdString(c.name));
    item->setText(1, QString::number(c.raDeg, 'f', 4));
    item->setText(2, QString::number(c.decDeg, 'f', 4));
    item->setText(
        3, row.byCoordinates ? tr("by coordinates") : QString::fromStdString(row.entry.kind));
    item->setText(4, QString::fromStdString(row.entry.notes));
    item->setToolTip(0, QString::fromStdString(row.entry.reference));
    item->setData(0, Qt::UserRole, static_cast<int>(list_->topLevelItemCount() - 1));
}

void ObservationsPage::setFilter(const QString& text) {
    const QStringList words = text.simplified().split(QLatin1Char(' '), Qt::SkipEmptyParts);
    const QString key = nameKey(text);
    for (int k = 0; k < list_->topLevelItemCount(); ++k) {
        QTreeWidgetItem* item = list_->topLevelItem(k);
        bool match = key.isEmpty() || nameKey(item->text(0)).contains(key);
        if (!match) {
            QString all;
            for (int c = 0; c < list_->columnCount(); ++c) all += item->text(c) + QLatin1Char(' ');
            match = true;
            for (const QString& w : words) match = match && all.contains(w, Qt::CaseInsensitive);
        }
        item->setHidden(!match);
    }
}

std::optional<sky::SourceCoordinates> ObservationsPage::selectedSource() const {
    const QList<QTreeWidgetItem*> items = list_->selectedItems();
    if (items.isEmpty()) return std::nullopt;
    const int index = items.front()->data(0, Qt::UserRole).toInt();
    if (index < 0 || index >= static_cast<int>(sources_.size())) return std::nullopt;
    return sources_[static_cast<std::size_t>(index)].entry.coordinates;
}

bool ObservationsPage::selectSource(const QString& name) {
    const QString key = nameKey(name);
    for (int k = 0; k < list_->topLevelItemCount(); ++k) {
        QTreeWidgetItem* item = list_->topLevelItem(k);
        if (item->isHidden() || nameKey(item->text(0)) != key) continue;
        list_->setCurrentItem(item);
        item->setSelected(true);
        return true;
    }
    return false;
}

bool ObservationsPage::addSourceByCoordinates() {
    sky::SourceCoordinates c;
    std::string error;
    if (!parseSourceCoordinates(coordName_->text().toStdString(), coordRa_->text().toStdString(),
                                coordDec_->text().toStdString(), c, error)) {
        coordError_->setText(QString::fromStdString(error));
        return false;
    }
    coordError_->clear();
    SourceRow row;
    row.entry.coordinates = c;
    row.entry.kind = "coordinates";
    row.byCoordinates = true;
    sources_.push_back(row);
    addSourceRow(row);
    QTreeWidgetItem* item = list_->topLevelItem(list_->topLevelItemCount() - 1);
    item->setHidden(false);
    list_->setCurrentItem(item);
    item->setSelected(true);
    list_->scrollToItem(item);
    return true;
}

double ObservationsPage::nowUnixS() const {
    if (client_.haveSnapshot()) return client_.snapshot().utcUnixS;
    return static_cast<double>(QDateTime::currentMSecsSinceEpoch()) / 1000.0;
}

void ObservationsPage::onSourceSelected() {
    const std::optional<sky::SourceCoordinates> source = selectedSource();
    ++visibilityRequest_;
    add_->setEnabled(source.has_value());
    preview_->setEnabled(source.has_value());
    if (!source) {
        plot_->clearCurve(tr("Select a source to see its visibility"));
        visibilitySummary_->clear();
        return;
    }
    plot_->clearCurve(
        tr("Computing the visibility of %1 …").arg(QString::fromStdString(source->name)));
    visibilitySummary_->setText(tr("Computing …"));
    emit requestVisibility(visibilityRequest_, *source, nowUnixS());
}

void ObservationsPage::onVisibility(quint64 request, const VisibilityCurve& curve) {
    if (request != visibilityRequest_) return;  // a later selection is on its way
    plot_->setCurve(curve);
    const QString name = QString::fromStdString(curve.source.name);
    if (!curve.error.empty()) {
        visibilitySummary_->setText(tr("%1: %2").arg(name, QString::fromStdString(curve.error)));
    } else if (curve.windows.empty()) {
        visibilitySummary_->setText(
            tr("%1 is not observable between %2 and %3 (zenith-angle limit %4°, at least %5° "
               "from the Sun)")
                .arg(name, QString::fromStdString(sky::formatClockUtc(curve.fromUnixS)),
                     QString::fromStdString(sky::formatClockUtc(curve.toUnixS)))
                .arg(curve.maxZenithDeg)
                .arg(curve.minSunSeparationDeg));
    } else {
        QStringList spans;
        for (const sky::VisibilityWindow& w : curve.windows)
            spans << tr("%1 – %2").arg(QString::fromStdString(sky::formatClockUtc(w.startUnixS)),
                                       QString::fromStdString(sky::formatClockUtc(w.endUnixS)));
        visibilitySummary_->setText(tr("%1 observable %2 (zenith-angle limit %3°)")
                                        .arg(name, spans.join(QStringLiteral(", ")))
                                        .arg(curve.maxZenithDeg));
    }
    emit visibilityShown(name);
}

std::optional<obs::Observation> ObservationsPage::observationFromForm(QString* error) const {
    const auto fail = [&](const QString& why) -> std::optional<obs::Observation> {
        if (error) *error = why;
        return std::nullopt;
    };
    const std::optional<sky::SourceCoordinates> source = selectedSource();
    if (!source) return fail(tr("Select a source first"));
    obs::Observation o;
    o.source = *source;
    o.mode = static_cast<obs::Mode>(mode_->currentData().toInt());
    o.durationS = duration_->value();
    switch (static_cast<StartKind>(startKind_->currentData().toInt())) {
        case StartKind::NowPlusMargin:
            o.startUnixS = std::round(nowUnixS() + startMargin_->value());
            break;
        case StartKind::AtUtc: {
            double t = 0.0;
            std::string why;
            if (!sky::parseIso8601(startUtc_->text().trimmed().toStdString(), t, why))
                return fail(tr("Start: %1").arg(QString::fromStdString(why)));
            o.startUnixS = t;
            break;
        }
        case StartKind::WhenVisible:
            o.startUnixS.reset();
            break;
    }
    o.onOff.offsetDeg = offOffset_->value();
    o.onOff.cycles = cycles_->value();
    obs::parseOffsetFrame(offFrame_->currentData().toString().toStdString(), o.onOff.frame);
    if (o.mode == obs::Mode::OnOff && o.onOff.offsetDeg == 0.0)
        return fail(tr("Off offset: 0 puts the off position on the source"));
    obs::parseOffsetFrame(mapFrame_->currentData().toString().toStdString(), o.otf.frame);
    o.otf.widthDeg = mapWidth_->value();
    o.otf.heightDeg = mapHeight_->value();
    o.otf.rowSpacingDeg = rowSpacing_->value();
    o.otf.scanSpeedDegPerS = scanSpeed_->value();
    if (error) error->clear();
    return o;
}

void ObservationsPage::setStatus(QLabel* label, const QString& text, bool error) {
    label->setText(text);
    label->setStyleSheet(error ? QStringLiteral("color: #b00000;") : QString());
}

void ObservationsPage::addToQueue() {
    QString error;
    const std::optional<obs::Observation> o = observationFromForm(&error);
    if (!o) {
        setStatus(addStatus_, error, true);
        return;
    }
    const QString what = tr("add %1 %2")
                             .arg(QString::fromStdString(o->source.name),
                                  QString::fromLatin1(obs::toString(o->mode)));
    setStatus(addStatus_, tr("Checking %1 …").arg(what), false);
    pendingAdds_.insert(client_.send(Command::add(*o), what));
}

void ObservationsPage::onReplied(quint64 id, const QString& what,
                                 const service::CommandReply& reply) {
    if (!pendingAdds_.remove(id)) return;
    if (reply.accepted) {
        setStatus(addStatus_, tr("Added observation %1 (%2)").arg(reply.id).arg(what), false);
        emit observationAdded(reply.id);
    } else {
        const QString reason = QString::fromStdString(reply.reason);
        setStatus(addStatus_, tr("Refused (%1): %2").arg(what, reason), true);
        emit addRefused(reason);
    }
}

void ObservationsPage::previewSelected() {
    QString error;
    const std::optional<obs::Observation> o = observationFromForm(&error);
    if (!o) {
        setStatus(previewStatus_, error, true);
        return;
    }
    ++previewRequest_;
    setStatus(previewStatus_, tr("Planning the path …"), false);
    emit requestPreview(previewRequest_, *o, nowUnixS());
}

void ObservationsPage::onPreview(quint64 request, const PathPreview& preview) {
    if (request != previewRequest_) return;
    if (!preview.error.empty()) {
        setStatus(previewStatus_, tr("No path: %1").arg(QString::fromStdString(preview.error)),
                  true);
        return;
    }
    setStatus(previewStatus_,
              tr("Path of %1 points from %2 shown in the 3D view")
                  .arg(preview.feedPointsM.size())
                  .arg(QString::fromStdString(sky::formatIso8601(preview.startUnixS))),
              false);
    emit previewPath(preview.feedPointsM);
}

void ObservationsPage::onSnapshot(const service::ServiceSnapshot& snapshot) {
    plot_->setNow(snapshot.utcUnixS);
    updateStartField();
}

void ObservationsPage::updateModeParams() {
    const auto mode = static_cast<obs::Mode>(mode_->currentData().toInt());
    modeParams_->setCurrentIndex(mode == obs::Mode::OnOff ? 1 : mode == obs::Mode::Otf ? 2 : 0);
}

void ObservationsPage::updateStartField() {
    const auto kind = static_cast<StartKind>(startKind_->currentData().toInt());
    startMargin_->setEnabled(kind == StartKind::NowPlusMargin);
    startUtc_->setReadOnly(kind != StartKind::AtUtc);
    if (kind == StartKind::NowPlusMargin) {
        const QString text = QString::fromStdString(
            sky::formatIso8601(std::round(nowUnixS() + startMargin_->value())));
        if (startUtc_->text() != text) startUtc_->setText(text);
    } else if (kind == StartKind::WhenVisible) {
        startUtc_->setText(tr("as soon as visible"));
    } else if (startUtc_->text() == tr("as soon as visible")) {
        startUtc_->setText(QString::fromStdString(
            sky::formatIso8601(std::round(nowUnixS() + startMargin_->value()))));
    }
}

}  // namespace m3::ui
