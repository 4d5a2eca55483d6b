// vtpToCsv: one .vtp file of a run as CSV on stdout: x, y, z, then every point array (a vector
// array as one column per component, name:0, name:1, ...), one row per particle. For gnuplot
// pictures and scripts that cannot read VTK's appended binary format.
// Usage: vtpToCsv FILE.vtp [ARRAY ...]     (no ARRAY: all of them)
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    if (argc < 2 || std::string(argv[1]) == "-help")
    {
        std::printf("Usage: vtpToCsv FILE.vtp [ARRAY ...]\n"
                    "Writes x,y,z and the point arrays (all, or those named) as CSV to stdout.\n");
        return argc < 2 ? 1 : 0;
    }
    if (!std::filesystem::exists(argv[1]))
    {
        std::fprintf(stderr, "vtpToCsv: cannot open %s\n", argv[1]);
        return 1;
    }
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(argv[1]);
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    if (!poly || poly->GetNumberOfPoints() == 0)
    {
        std::fprintf(stderr, "vtpToCsv: %s holds no points\n", argv[1]);
        return 1;
    }
    std::vector<vtkDataArray*> arrays;
    auto* pd = poly->GetPointData();
    if (argc > 2)
        for (int a = 2; a < argc; ++a)
        {
            vtkDataArray* arr = pd->GetArray(argv[a]);
            if (!arr)
            {
                std::fprintf(stderr, "vtpToCsv: %s has no point array '%s'\n", argv[1], argv[a]);
                return 1;
            }
            arrays.push_back(arr);
        }
    else
        for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
            if (pd->GetArray(a)) arrays.push_back(pd->GetArray(a));
    std::string header = "x,y,z";
    for (auto* arr : arrays)
    {
        const int nc = arr->GetNumberOfComponents();
        for (int c = 0; c < nc; ++c)
            header += "," + std::string(arr->GetName()) + (nc > 1 ? ":" + std::to_string(c) : "");
    }
    std::printf("%s\n", header.c_str());
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
    {
        double x[3];
        poly->GetPoint(i, x);
        std::printf("%.9g,%.9g,%.9g", x[0], x[1], x[2]);
        for (auto* arr : arrays)
            for (int c = 0; c < arr->GetNumberOfComponents(); ++c)
                std::printf(",%.9g", arr->GetComponent(i, c));
        std::printf("\n");
    }
    return 0;
}
