// The QC table as a Qt model: one row per fix (or per flagged fix), the columns a biologist
// checks. Wraps a QcTable it does not own; formats, never computes.
#pragma once

#include <QAbstractTableModel>
#include <QString>
#include <vector>

#include "core/track/QcSeverity.h"
#include "core/track/QcTable.h"

namespace sharksim::app {

class QcTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    kRowColumn,  // the line in the file
    kTimeColumn,
    kStationColumn,  // acoustic receiver; the window hides it for files without one
    kTSecondsColumn,
    kXColumn,
    kYColumn,
    kSpeedColumn,
    kSeverityColumn,  // excluded, check (an excluding flag the user overrode), note, -
    kFlagsColumn,
    kUsedColumn,
    kColumnCount
  };

  explicit QcTableModel(QObject* parent = nullptr);

  // `table` must outlive the model or be replaced first; nullptr empties the model.
  void setTable(const QcTable* table);
  const QcTable* table() const { return table_; }

  // Only fixes with at least one flag (the default): what needs a look.
  void setFlaggedOnly(bool flagged_only);
  bool flaggedOnly() const { return flagged_only_; }

  // Index into table()->fixes of a model row, and back (-1 when the fix is not shown).
  std::size_t fixIndex(int row) const { return rows_.at(static_cast<std::size_t>(row)); }
  int rowOfFix(std::size_t fix_index) const;

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;
  // The used column is a check box: ticking it asks (useToggled) to force the fix in or out.
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  // Rows changed in place (after an override): repaint without losing the selection.
  void refresh();

  // The role a sort proxy sorts by: numbers for numeric columns, severity rank, text otherwise.
  static constexpr int kSortRole = Qt::UserRole + 1;

 signals:
  void useToggled(std::size_t fix_index, bool use);

 private:
  void rebuildRows();

  const QcTable* table_ = nullptr;
  bool flagged_only_ = true;
  std::vector<std::size_t> rows_;
};

// The severity column's text (core/track/QcSeverity.h), translatable.
QString qcSeverityText(QcSeverity severity);

// "11 of 678 fixes flagged, 669 used: exact_duplicate 3, ..." for the dock's label.
QString flagCountsText(const QcTable& table);
// Every flag with a count and its description, as rich text for a tool tip.
QString flagCountsToolTip(const QcTable& table);
// The families of the flags, as the view's legend names them: "duplicate", "speed, spike"; the
// table's compact flags column (exact_duplicate and duplicate_time are both "duplicate").
QString flagFamiliesText(std::uint32_t flags);
// "name: description" of each flag set in `flags`, one per line.
QString flagDescriptions(std::uint32_t flags);

}  // namespace sharksim::app
