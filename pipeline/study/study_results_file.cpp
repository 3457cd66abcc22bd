#include "pipeline/study/study_results_file.hpp"

#include "pipeline/files/atomic_file.hpp"

#include <hdf5.h>
#include <hdf5_hl.h>
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace cvs {

namespace {

void check_study_call(herr_t status, const std::filesystem::path& file, const std::string& what) {
  if (status < 0) throw std::runtime_error(file.string() + ": HDF5 failed " + what);
}

void write_table(hid_t location, const char* name, std::size_t rows, std::size_t columns, const std::vector<double>& values,
                 const std::filesystem::path& file) {
  const hsize_t dimensions[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(columns)};
  check_study_call(H5LTmake_dataset_double(location, name, 2, dimensions, values.data()), file, std::string("writing ") + name);
}

void write_vector(hid_t location, const std::string& name, const std::vector<double>& values, const std::filesystem::path& file) {
  const hsize_t dimensions[1] = {static_cast<hsize_t>(values.size())};
  check_study_call(H5LTmake_dataset_double(location, name.c_str(), 1, dimensions, values.data()), file, "writing " + name);
}

// A new group under `location`; `path` names it in errors.
hid_t create_group(hid_t location, const std::string& name, const std::string& path, const std::filesystem::path& file) {
  const hid_t group = H5Gcreate2(location, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  check_study_call(group < 0 ? -1 : 0, file, "creating " + path);
  return group;
}

std::string string_attribute(hid_t root, const char* name, const std::filesystem::path& file) {
  hsize_t dimensions = 0;
  H5T_class_t type_class;
  size_t size = 0;
  if (H5LTget_attribute_info(root, "/", name, &dimensions, &type_class, &size) < 0)
    throw std::runtime_error(file.string() + ": not a study results file (no attribute " + name + ")");
  std::string text(size, '\0');
  check_study_call(H5LTget_attribute_string(root, "/", name, text.data()), file, std::string("reading ") + name);
  while (!text.empty() && text.back() == '\0') text.pop_back();
  return text;
}

} // namespace

void write_study_results(const std::filesystem::path& file, const StudyResults& results) {
  replace_file_atomically(file, [&](const std::filesystem::path& temporary) {
    const hid_t root = H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (root < 0) throw std::runtime_error(file.string() + ": cannot create the HDF5 file");
    try {
      const std::size_t runs = results.runs.size(), inputs = results.input_names.size(), outputs = results.output_labels.size();
      std::vector<double> input_table, output_table, completed;
      nlohmann::json errors = nlohmann::json::array();
      for (const StudyRun& run : results.runs) {
        if (run.inputs.size() != inputs || run.outputs.size() != outputs)
          throw std::invalid_argument(file.string() + ": a run holds " + std::to_string(run.inputs.size()) + " inputs and " +
                                      std::to_string(run.outputs.size()) + " outputs, not " + std::to_string(inputs) + " and " +
                                      std::to_string(outputs));
        input_table.insert(input_table.end(), run.inputs.begin(), run.inputs.end());
        output_table.insert(output_table.end(), run.outputs.begin(), run.outputs.end());
        errors.push_back(run.error);
        completed.push_back(run.completed ? 1.0 : 0.0);
      }
      write_table(root, "inputs", runs, inputs, input_table, file);
      write_table(root, "outputs", runs, outputs, output_table, file);
      check_study_call(H5LTmake_dataset_string(root, "errors", errors.dump().c_str()), file, "writing errors");
      write_vector(root, "completed", completed, file);
      for (const auto& [name, value] :
           {std::pair<const char*, std::string>{"study", results.study}, {"case_file", results.case_file}, {"key", results.key},
            {"input_names", nlohmann::json(results.input_names).dump()}, {"output_labels", nlohmann::json(results.output_labels).dump()}})
        check_study_call(H5LTset_attribute_string(root, "/", name, value.c_str()), file, std::string("writing ") + name);
      if (!results.indices.empty()) {
        const hid_t sobol = create_group(root, "sobol", "/sobol", file);
        for (std::size_t o = 0; o < results.indices.size(); ++o) {
          if (!results.indices[o]) continue;
          const SobolIndices& indices = *results.indices[o];
          const hid_t group = create_group(sobol, results.output_labels[o], "/sobol/" + results.output_labels[o], file);
          auto column = [&](const std::vector<SensitivityIndex>& list, double SensitivityIndex::*member) {
            std::vector<double> values;
            for (const SensitivityIndex& index : list) values.push_back(index.*member);
            return values;
          };
          write_vector(group, "first_order", column(indices.first_order, &SensitivityIndex::value), file);
          write_vector(group, "first_order_low", column(indices.first_order, &SensitivityIndex::low), file);
          write_vector(group, "first_order_high", column(indices.first_order, &SensitivityIndex::high), file);
          write_vector(group, "total", column(indices.total, &SensitivityIndex::value), file);
          write_vector(group, "total_low", column(indices.total, &SensitivityIndex::low), file);
          write_vector(group, "total_high", column(indices.total, &SensitivityIndex::high), file);
          const double rows_used = indices.rows_used;
          check_study_call(H5LTset_attribute_double(group, "first_order", "variance", &indices.variance, 1), file, "writing variance");
          check_study_call(H5LTset_attribute_double(group, "first_order", "rows_used", &rows_used, 1), file, "writing rows_used");
          H5Gclose(group);
        }
        H5Gclose(sobol);
      }
      if (!results.effects.empty()) {
        const hid_t morris = create_group(root, "morris", "/morris", file);
        for (std::size_t o = 0; o < results.effects.size(); ++o) {
          if (!results.effects[o]) continue;
          const ElementaryEffects& effects = *results.effects[o];
          const hid_t group = create_group(morris, results.output_labels[o], "/morris/" + results.output_labels[o], file);
          std::vector<double> mean_absolute, low, high, used;
          for (const SensitivityIndex& index : effects.mean_absolute) {
            mean_absolute.push_back(index.value);
            low.push_back(index.low);
            high.push_back(index.high);
          }
          for (const int count : effects.effects_used) used.push_back(count);
          write_vector(group, "mu", effects.mean, file);
          write_vector(group, "mu_star", mean_absolute, file);
          write_vector(group, "mu_star_low", low, file);
          write_vector(group, "mu_star_high", high, file);
          write_vector(group, "sigma", effects.standard_deviation, file);
          write_vector(group, "effects_used", used, file);
          H5Gclose(group);
        }
        H5Gclose(morris);
      }
    } catch (...) {
      H5Fclose(root);
      throw;
    }
    check_study_call(H5Fclose(root), file, "closing the file");
  });
}

StudyResults read_study_results(const std::filesystem::path& file) {
  const hid_t root = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (root < 0) throw std::runtime_error(file.string() + ": cannot open the HDF5 file");
  StudyResults results;
  try {
    results.study = string_attribute(root, "study", file);
    results.case_file = string_attribute(root, "case_file", file);
    results.key = string_attribute(root, "key", file);
    results.input_names = nlohmann::json::parse(string_attribute(root, "input_names", file)).get<std::vector<std::string>>();
    results.output_labels = nlohmann::json::parse(string_attribute(root, "output_labels", file)).get<std::vector<std::string>>();
    auto read_table = [&](const char* name, std::size_t columns) {
      hsize_t dimensions[2] = {0, 0};
      check_study_call(H5LTget_dataset_info(root, name, dimensions, nullptr, nullptr), file, std::string("reading ") + name);
      if (dimensions[1] != columns) throw std::runtime_error(file.string() + ": /" + name + " has the wrong number of columns");
      std::vector<double> values(static_cast<std::size_t>(dimensions[0] * dimensions[1]));
      check_study_call(H5LTread_dataset_double(root, name, values.data()), file, std::string("reading ") + name);
      return std::make_pair(static_cast<std::size_t>(dimensions[0]), values);
    };
    const auto [runs, input_table] = read_table("inputs", results.input_names.size());
    const auto [output_runs, output_table] = read_table("outputs", results.output_labels.size());
    if (output_runs != runs) throw std::runtime_error(file.string() + ": /inputs and /outputs hold different runs");
    hsize_t length = 0;
    H5T_class_t type_class;
    size_t size = 0;
    check_study_call(H5LTget_dataset_info(root, "errors", &length, &type_class, &size), file, "reading errors");
    std::string text(size, '\0');
    check_study_call(H5LTread_dataset_string(root, "errors", text.data()), file, "reading errors");
    while (!text.empty() && text.back() == '\0') text.pop_back();
    const auto errors = nlohmann::json::parse(text).get<std::vector<std::string>>();
    std::vector<double> completed(runs);
    check_study_call(H5LTread_dataset_double(root, "completed", completed.data()), file, "reading completed");
    const std::size_t k = results.input_names.size(), m = results.output_labels.size();
    for (std::size_t r = 0; r < runs; ++r) {
      StudyRun run;
      run.inputs.assign(input_table.begin() + static_cast<long>(r * k), input_table.begin() + static_cast<long>((r + 1) * k));
      run.outputs.assign(output_table.begin() + static_cast<long>(r * m), output_table.begin() + static_cast<long>((r + 1) * m));
      run.error = r < errors.size() ? errors[r] : "";
      run.completed = completed[r] != 0.0;
      results.runs.push_back(std::move(run));
    }
  } catch (...) {
    H5Fclose(root);
    throw;
  }
  H5Fclose(root);
  return results;
}

} // namespace cvs
