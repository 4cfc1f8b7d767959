#include "shard/gui/setup_panel/add_body_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <stdexcept>

#include "shard/gui/case/case_document.hpp"

namespace shard::gui {
namespace {

/// The numbers of a field ("1, 0, 0"); throws naming the field.
std::vector<double> numbers_of(const QLineEdit* field, const QString& label, int count) {
  std::vector<double> values;
  const QStringList parts = field->text().split(QRegularExpression("[,\\s;]+"), Qt::SkipEmptyParts);
  for (const QString& part : parts) {
    bool ok = false;
    values.push_back(part.toDouble(&ok));
    if (!ok)
      throw std::invalid_argument(label.toStdString() + ": '" + part.toStdString() +
                                  "' is not a number");
  }
  if (count > 0 && !values.empty() && static_cast<int>(values.size()) != count)
    throw std::invalid_argument(label.toStdString() + ": give " + std::to_string(count) +
                                " numbers");
  return values;
}

double number_of(const QLineEdit* field, const QString& label) {
  const auto values = numbers_of(field, label, 1);
  if (values.empty()) throw std::invalid_argument(label.toStdString() + ": a number is needed");
  return values.front();
}

QString zeros(int dimension) {
  QStringList parts;
  for (int i = 0; i < dimension; ++i)
    parts << "0";
  return parts.join(", ");
}

const QString geometry_file_label = "geometry file";

}  // namespace

AddBodyDialog::AddBodyDialog(int dimension, const QStringList& materials, QString case_path,
                             QWidget* parent)
    : QDialog(parent), dimension_(dimension), case_path_(std::move(case_path)) {
  setWindowTitle("Add a body");
  name_ = new QLineEdit("body", this);
  material_ = new QComboBox(this);
  material_->setEditable(true);
  material_->addItems(materials);
  shape_ = new QComboBox(this);
  pages_ = new QStackedWidget(this);
  // The primitives the case's dimension fills (docs/case-file.md, shape), with example sizes in
  // metres that the user edits.
  struct Primitive {
    QString type;
    QList<QPair<QString, QString>> fields;
  };
  QList<Primitive> primitives;
  if (dimension == 3) {
    primitives = {{"box", {{"min", "0, 0, 0"}, {"max", "0.01, 0.01, 0.01"}}},
                  {"cylinder",
                   {{"base_centre", "0, 0, 0"},
                    {"axis", "0, 0, 1"},
                    {"radius", "0.005"},
                    {"length", "0.02"},
                    {"inner_radius", "0"}}},
                  {"sphere", {{"centre", "0, 0, 0"}, {"radius", "0.005"}, {"inner_radius", "0"}}}};
  } else if (dimension == 2) {
    primitives = {{"box", {{"min", "0, 0"}, {"max", "0.01, 0.01"}}},
                  {"disc", {{"centre", "0, 0"}, {"radius", "0.005"}}}};
  } else {
    primitives = {{"box", {{"min", "0"}, {"max", "0.01"}}}};
  }
  for (const Primitive& primitive : primitives) {
    shape_->addItem(primitive.type);
    auto* page = new QWidget(pages_);
    auto* form = new QFormLayout(page);
    for (const auto& [key, example] : primitive.fields) {
      auto* field = new QLineEdit(example, page);
      form->addRow(key + " [m]", field);
      primitive_fields_.push_back({primitive.type + "/" + key, field});
    }
    pages_->addWidget(page);
  }
  // The geometry file page.
  file_ = new QLineEdit(this);
  scale_ = new QLineEdit("1", this);
  translate_ = new QLineEdit(zeros(dimension), this);
  rotate_ = new QLineEdit(dimension == 3 ? "0, 0, 0" : QString(), this);
  rotate_->setEnabled(dimension == 3);
  repair_ = new QCheckBox("repair a triangle mesh that fails the mesh checks", this);
  repair_->setEnabled(dimension == 3);
  if (dimension >= 2) {
    shape_->addItem(geometry_file_label);
    auto* page = new QWidget(pages_);
    auto* form = new QFormLayout(page);
    auto* row = new QHBoxLayout;
    row->addWidget(file_, 1);
    auto* browse = new QPushButton("Browse...", page);
    row->addWidget(browse);
    connect(browse, &QPushButton::clicked, this, &AddBodyDialog::choose_file);
    form->addRow("file", row);
    form->addRow("scale [m per file unit]", scale_);
    form->addRow("translate [m]", translate_);
    form->addRow("rotate [deg about x, y, z]", rotate_);
    form->addRow(repair_);
    pages_->addWidget(page);
  }
  connect(shape_, qOverload<int>(&QComboBox::currentIndexChanged), pages_,
          &QStackedWidget::setCurrentIndex);

  spacing_ = new QLineEdit("0.0005", this);
  velocity_ = new QLineEdit(zeros(dimension), this);
  fill_ = new QComboBox(this);
  fill_->addItems({"", "lattice", "hcp", "polar", "relaxed", "mesh"});
  fill_->setToolTip("How the shape is filled (docs/case-file.md, shape.fill); empty: the lattice");

  auto* form = new QFormLayout;
  form->addRow("name", name_);
  form->addRow("material", material_);
  form->addRow("shape", shape_);
  form->addRow(pages_);
  form->addRow("spacing [m]", spacing_);
  form->addRow("fill", fill_);
  form->addRow("velocity [m/s]", velocity_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);
}

QLineEdit* AddBodyDialog::primitive_field(const QString& name) const {
  const QString prefix = shape_->currentText() + "/";
  for (const auto& [key, field] : primitive_fields_)
    if (key == prefix + name) return field;
  return nullptr;
}

void AddBodyDialog::choose_file() {
  const QString file = QFileDialog::getOpenFileName(
      this, "Geometry file", QFileInfo(case_path_).absolutePath(),
      "Geometry (*.step *.stp *.iges *.igs *.brep *.geo *.msh *.stl *.obj *.off *.ply);;All (*)");
  if (!file.isEmpty()) file_->setText(file);
}

toml::table AddBodyDialog::entry() const {
  BodySettings body;
  body.name = name_->text().trimmed().toStdString();
  body.material = material_->currentText().trimmed().toStdString();
  body.spacing = number_of(spacing_, "spacing");
  body.velocity = numbers_of(velocity_, "velocity", dimension_);
  if (std::all_of(body.velocity.begin(), body.velocity.end(), [](double v) { return v == 0; }))
    body.velocity.clear();
  const std::string fill = fill_->currentText().toStdString();
  const QString type = shape_->currentText();
  if (type == geometry_file_label) {
    Placement placement;
    placement.scale = number_of(scale_, "scale");
    placement.translate = numbers_of(translate_, "translate", dimension_);
    if (dimension_ == 3) placement.rotate_deg = numbers_of(rotate_, "rotate", 3);
    const std::filesystem::path file = file_->text().trimmed().toStdString();
    if (file.empty()) throw std::invalid_argument("file: choose a geometry file");
    return body_from_geometry_file(body, case_relative_path(file, case_path_.toStdString()),
                                   placement, fill, 0.0, repair_->isChecked());
  }
  auto field = [this, &type](const char* key) {
    for (const auto& [name, line] : primitive_fields_)
      if (name == type + "/" + key) return line;
    throw std::logic_error("no field " + std::string(key));
  };
  toml::table shape;
  if (type == "box") {
    shape = box_shape(numbers_of(field("min"), "min", dimension_),
                      numbers_of(field("max"), "max", dimension_), fill);
  } else if (type == "cylinder") {
    shape = cylinder_shape(
        numbers_of(field("base_centre"), "base_centre", 3), numbers_of(field("axis"), "axis", 3),
        number_of(field("radius"), "radius"), number_of(field("length"), "length"),
        number_of(field("inner_radius"), "inner_radius"), fill);
  } else if (type == "sphere") {
    shape =
        sphere_shape(numbers_of(field("centre"), "centre", 3), number_of(field("radius"), "radius"),
                     number_of(field("inner_radius"), "inner_radius"), fill);
  } else if (type == "disc") {
    shape = disc_shape(numbers_of(field("centre"), "centre", 2),
                       number_of(field("radius"), "radius"), fill);
  }
  return body_from_primitive(body, std::move(shape));
}

}  // namespace shard::gui
