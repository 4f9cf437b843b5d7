// The sound-card capture source of the Plasma tab: an audio interface is a real 24-bit ADC
// for the article's 1–10 000 Hz band. Qt Multimedia's QAudioSource delivers frames on the
// GUI thread; they are converted to counts and pushed into the core's PushSource, which the
// pipeline reads on the worker thread. This is the template for a DAQ driver: open the
// device, say its rate and scale in SignalInfo, push() what it delivers, finish() on close.
#pragma once

#include "plasma/source.h"

#include <QObject>
#include <QString>

#include <memory>

class QAudioSource;
class QIODevice;

class SoundCardCapture : public QObject
{
    Q_OBJECT
public:
    explicit SoundCardCapture(QObject* parent = nullptr);
    ~SoundCardCapture() override;

    /// The default input device's description, or "" when the machine has none.
    static QString deviceName();
    /// "No audio capture device on this machine" or the device and its format.
    static QString availability();
    /// Open the default input (mono, the device's preferred rate); `fullScale_v` is the
    /// voltage of a full-scale sample at the input, `shunt_ohm` the sensing resistor.
    /// False with `error` set when there is no device or it cannot be opened.
    bool start(double fullScale_v, double shunt_ohm, QString* error);
    void stop();
    std::shared_ptr<verstak::plasma::PushSource> queue() const { return queue_; }

private:
    void readAvailable();

    QAudioSource* audio_ = nullptr;
    QIODevice* io_ = nullptr;
    std::shared_ptr<verstak::plasma::PushSource> queue_;
    int bytesPerSample_ = 2;
    int channels_ = 1;
    std::vector<std::int32_t> converted_;
};
