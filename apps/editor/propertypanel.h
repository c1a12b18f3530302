#pragma once
// The property panel: widgets generated from the selected processor's properties by their
// core class; every edit is an undoable SetProperty command applied live. Property types it
// has no widget for get a text field with the exact string form.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <QScrollArea>
#include <QString>
#include <QWidget>

#include "core/transferfunction.h"

namespace lucent {
class Property;
class Processor;
class Volume;
}  // namespace lucent

namespace lucent::editor {

class EditorDocument;

/// Transfer function keys over the volume's histogram: drag a key to move it (x: intensity,
/// y: opacity), double-click the background to add a key, double-click a key to pick its
/// color, right-click a key to remove it.
class TransferFunctionEditor : public QWidget {
    Q_OBJECT
public:
    explicit TransferFunctionEditor(QWidget* parent = nullptr);
    void setTransferFunction(const TransferFunction& tf);
    /// Bin counts over normalized intensity [0,1]; empty hides the histogram.
    void setHistogram(std::vector<double> bins);
    const std::vector<double>& histogram() const { return bins_; }
    const std::vector<TFKey>& keys() const { return keys_; }
    QSize sizeHint() const override { return {260, 130}; }
    QSize minimumSizeHint() const override { return {160, 100}; }

signals:
    void editStarted();
    void edited(const lucent::TransferFunction& tf);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;

private:
    QRectF plotRect() const;
    QPointF toWidget(float x, float alpha) const;
    int keyAt(QPointF pos) const;
    void emitEdited();

    std::vector<TFKey> keys_;
    std::vector<double> bins_;
    int dragged_ = -1;
};

class PropertyPanel : public QScrollArea {
    Q_OBJECT
public:
    explicit PropertyPanel(EditorDocument& doc, QWidget* parent = nullptr);
    /// Shows the properties of the named processor ("" clears the panel).
    void showProcessor(const QString& name);
    QString processorName() const { return name_; }

public slots:
    /// After an evaluation: volumes may have arrived for the histogram.
    void refreshHistograms();

signals:
    void message(const QString& text, int level);

private:
    void rebuild();
    QWidget* makeEditor(Property& prop);
    void commit(const std::string& path, const std::string& value);
    void showLinkMenu(Property& prop, const QPoint& globalPos);
    std::shared_ptr<const Volume> volumeFor(const Processor& p) const;

    EditorDocument& doc_;
    QString name_;
    /// Refreshes a widget from its property's value (after undo, links, the canvas).
    std::map<std::string, std::function<void()>> refreshers_;
    std::vector<TransferFunctionEditor*> tfEditors_;
    std::weak_ptr<const Volume> histogramVolume_;
    std::vector<double> histogram_;
};

}  // namespace lucent::editor
